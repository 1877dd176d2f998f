#pragma once
// Drawing a robot start for a variant (docs/evaluation.md, "Families", start): a free pose in
// front of one random object, with the camera turned so that the first detection finds it, as
// the paper assumes (Sec. VII-B: one object is found at the start).

#include <optional>
#include <random>
#include <string>

#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/robot/run_world.h"

namespace asr::sim {

struct DrawnStart {
  RobotStart start;
  std::string object;  // "type/id" of the object it faces
};

// One object of `c` drawn uniformly, then up to `max_tries` poses around it: the camera pivot at
// a horizontal distance uniform in [0.2 m, fcp] and a bearing uniform in [0, 2 pi) from the
// object's centre, tilted at the centre, pan uniform within the PTU limits. A pose is kept when
// the robot's body is clear (robot radius + navigation clearance), its cell is connected to the
// constellation's own start on the floor map inflated by the robot radius, and the simulated
// detector sees the object from it (sim/detection/object_detector.h, noise-free). Nothing when
// no try succeeds (`failure` then says which object).
std::optional<DrawnStart> drawStart(const Scenario& s, const Constellation& c,
                                    const RunWorld& world, MeshLibrary& meshes,
                                    std::mt19937_64& rng, std::string& failure,
                                    int max_tries = 2000);

}  // namespace asr::sim
