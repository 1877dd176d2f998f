#pragma once
// Test support, not part of the product (the renderer runs no search logic): step records of a
// made-up object search in a scenario's constellation, made without a strategy, for the step
// pictures' tests and the render benchmark. The predicted poses are
// the true poses of the objects not found yet, jittered (seeded); the NBV is the real
// nbv::estimateNbv; the robot reaches each NBV exactly and detects the searched objects inside
// its stereo frustum; found objects leave the cloud and updateSet retires the lines looked along.
// The floor map comes from the simulator (sim/navigation/occupancy_rasterizer.h).

#include <cstdint>
#include <vector>

#include "core/asr/step_record.h"
#include "core/geometry/occupancy_grid.h"
#include "core/scenario/scenario.h"

namespace asr::sim {

struct SampleSearchSpec {
  int max_steps = 3;
  int poses_per_object = 40;
  double position_jitter = 0.25;  // m, half-width of the uniform jitter in x and y
  double yaw_jitter = 0.5;        // rad, half-width
};

// Up to spec.max_steps records, fewer when every object is found or no view has utility.
std::vector<StepRecord> sampleSearch(const Scenario& scenario, const Constellation& constellation,
                                     const OccupancyGrid& map, const SampleSearchSpec& spec,
                                     std::uint64_t seed);

}  // namespace asr::sim
