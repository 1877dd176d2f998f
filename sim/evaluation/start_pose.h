#pragma once
// Robot starts for the variants of a batch (docs/evaluation.md, "Families", the start): free
// poses connected to the constellation's own start, either in front of one random object with
// the camera turned so that the first detection finds it, as the paper assumes (Sec. VII-B: one
// object is found at the start), or anywhere (the blind family). The same views tell the drop
// family whether an object it dropped is visible from somewhere.

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/occupancy_grid.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/detection/object_detector.h"
#include "sim/robot/run_world.h"

namespace asr::sim {

// The robot poses of one world that a start may take. Keeps references to its arguments: they
// must outlive it.
class StartPoses {
 public:
  StartPoses(const Scenario& s, const Constellation& c, const RunWorld& world, MeshLibrary& meshes);

  // Whether the robot may stand at (x, y): its body (robot radius + navigation clearance) is
  // clear and its cell is connected to the constellation's own start on the floor map inflated
  // by the robot's radius.
  bool isFree(double x, double y) const;

  // Up to `max_tries` poses around object `index` (constellation order): the camera pivot at a
  // horizontal distance uniform in [0.2 m, fcp] and a bearing uniform in [0, 2 pi) from the
  // object's centre, tilted at the centre, pan uniform within the PTU limits, the base turned to
  // match. The first that is free and from which the simulated detector (noise-free) sees the
  // object; nothing when no try is.
  std::optional<RobotStart> viewOf(int index, std::mt19937_64& rng, int max_tries) const;

  // The detector's objects, in constellation order.
  const std::vector<DetectableObject>& objects() const { return detector_.objects(); }

 private:
  const Scenario& s_;
  const RunWorld& world_;
  ObjectDetector detector_;
  OccupancyGrid inflated_;
  std::vector<bool> reachable_;
};

struct DrawnStart {
  RobotStart start;
  std::string object;  // "type/id" of the object it faces
};

// One object of `c` drawn uniformly, then StartPoses::viewOf it with `max_tries`. Nothing when no
// try succeeds (`failure` then says which object).
std::optional<DrawnStart> drawStart(const StartPoses& poses, std::mt19937_64& rng,
                                    std::string& failure, int max_tries = 2000);
// The same with the poses of `world` (of constellation `c` of `s`).
std::optional<DrawnStart> drawStart(const Scenario& s, const Constellation& c,
                                    const RunWorld& world, MeshLibrary& meshes,
                                    std::mt19937_64& rng, std::string& failure,
                                    int max_tries = 2000);

// The blind family's start: up to `max_tries` positions uniform over the room, each with a
// heading uniform in [-pi, pi) and pan and tilt uniform within the PTU's limits; the first that
// is free (StartPoses::isFree). Nothing need be in view. Nothing when no try is free (`failure`
// then says so).
std::optional<RobotStart> drawBlindStart(const Scenario& s, const StartPoses& poses,
                                         std::mt19937_64& rng, std::string& failure,
                                         int max_tries = 2000);

}  // namespace asr::sim
