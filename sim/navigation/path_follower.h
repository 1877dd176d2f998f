#pragma once
// Drives a differential-drive base along a planned path (docs/simulator.md, "Navigation"), one
// fixed time step at a time: when the heading error to the path exceeds turn_in_place_rad, stop
// and turn in place until it is below 2 degrees; otherwise drive with a speed that lets the base
// stop at the next corner sharper than 15 degrees (or the goal) within its acceleration limit,
// steering towards a point a little ahead on the path. At the goal position (within the
// tolerance) it turns in place to the goal heading. Every step that moves the base is checked
// against the world: a step into collision is undone and the follow stops as Blocked, unless
// the base is already within the goal tolerance (then it has arrived). Bounded by a maximum
// simulated time.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "sim/robot/diff_drive_base.h"

namespace asr::sim {

struct FollowerOptions {
  double time_step_s = 0.05;
  double goal_tolerance_m = 0.05;
  double goal_tolerance_rad = 3.0 * M_PI / 180;
  double max_time_s = 300;
  double lookahead_m = 0.3;                      // steering target ahead of the robot on the path
  double turn_in_place_rad = 20.0 * M_PI / 180;  // larger heading errors stop and turn first
  double record_spacing_m = 0.05;                // spacing of the recorded trace
};

enum class FollowStatus { Reached, Blocked, TimedOut, Missed };

struct FollowResult {
  FollowStatus status = FollowStatus::Reached;
  double duration_s = 0;  // simulated
  double distance_m = 0;  // travelled
};

// Whether the robot's body standing at (x, y) collides with the world.
using BodyCheck = std::function<bool(double x, double y)>;

class PathFollower {
 public:
  explicit PathFollower(const FollowerOptions& options);

  // `path` starts at (or near) the base's position; the last point is the goal. Appends the
  // positions driven (every record_spacing_m and the final one) to `trace`.
  FollowResult follow(DiffDriveBase& base, const std::vector<Eigen::Vector2d>& path,
                      double goal_heading, const BodyCheck& collides,
                      std::vector<Eigen::Vector2d>& trace) const;

 private:
  FollowerOptions options_;
};

}  // namespace asr::sim
