#pragma once
// What the ASR loop (paper Fig. 1) needs from a robot, and nothing more: its configuration and
// camera poses, the floor map, a clock, moving to a configuration and detecting object types.
// The simulator (sim/robot/simulated_robot.h) implements it; a real robot's adapter can too,
// without touching core. Frames and units: docs/conventions.md (metres, radians, seconds).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/episode/identity_catalogue.h"
#include "core/geometry/occupancy_grid.h"
#include "core/geometry/pose.h"
#include "core/robot/kinematics.h"

namespace asr {

// One detected object: which object of the run's catalogue (its type and instance id) and its
// measured pose.
struct Detection {
  ObjectId object;
  Pose3 X_WO = Pose3::Identity();
};

enum class MoveStatus {
  Reached,      // the base stopped within the goal tolerance and the PTU turned to the view
  Unreachable,  // no path to the goal (or the goal itself is blocked); the robot did not move
  Aborted,      // the base started but could not finish (blocked on the way, time out)
};

struct MoveResult {
  MoveStatus status = MoveStatus::Reached;
  RobotConfiguration reached;  // where the robot actually is afterwards (noise included)
  double distance_m = 0;       // travelled by the base
  double duration_s = 0;       // simulated time the move took
  std::string message;         // why it failed, for logs; empty on success
  // The base positions the drive passed (x, y, m), after the start, in order, ending where it
  // stopped: the planner's path as followed, so pictures draw the way around furniture. Empty
  // when the base did not move, or when a robot does not trace its drive (the episode then
  // joins the start and `reached` straight).
  std::vector<Eigen::Vector2d> path_W;
};

struct DetectionResult {
  std::vector<Detection> detections;
  double duration_s = 0;  // simulated time the detection took
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  virtual RobotConfiguration configuration() const = 0;
  virtual CameraPoses cameraPoses() const = 0;
  // The floor map at the robot's height, not inflated (the NBV search inflates it).
  virtual const OccupancyGrid& occupancyGrid() const = 0;
  // Simulated (or real) seconds since the start of the run.
  virtual double time() const = 0;

  // Drive the base to (goal.x, goal.y, goal.heading), then turn the PTU so the camera looks at
  // the view the goal configuration defines, as well as the reached base pose allows.
  virtual MoveResult moveTo(const RobotConfiguration& goal) = 0;
  // Run the object detectors for these types (of the run's catalogue) at the current camera
  // poses; detections name objects of the same catalogue.
  virtual DetectionResult detect(const std::vector<TypeId>& types) = 0;
};

}  // namespace asr
