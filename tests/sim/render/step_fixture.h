#pragma once
// A scenario with its floor map and a few step records of a sample search (sim/render/
// sample_steps.h), shared by the step-picture tests. Pictures are small so tests stay fast.

#include <memory>
#include <string>
#include <vector>

#include "core/asr/step_record.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"

namespace asr::sim::testing {

struct StepFixture {
  MeshLibrary meshes;
  Scenario scenario;
  const Constellation* constellation = nullptr;
  OccupancyGrid map;
  std::vector<StepRecord> steps;
};

// scenarios/<name>.yaml, constellation `number`, rendered at width x height (camera images
// camera_width wide), `max_steps` steps of the sample search with seed 7. Loaded once per
// argument set and kept for the test program's lifetime.
StepFixture& stepFixture(const std::string& name = "C1", int number = 1, int width = 320,
                         int height = 180, int camera_width = 160, int max_steps = 3);

}  // namespace asr::sim::testing
