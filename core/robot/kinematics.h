#pragma once
// Forward kinematics of the robot's mount chain (docs/conventions.md): base R on the floor at
// (x, y, heading) -> pan/tilt axes at `ptu_position_R` -> pan about +z, then tilt (positive looks
// up) -> camera pivot P at `pivot_offset_T` -> left and right cameras at +-baseline/2 along P's y.
// All camera frames use the project's convention: x along the view axis, y left, z up.

#include "core/geometry/pose.h"
#include "core/robot/robot_description.h"

namespace asr {

// A robot configuration C = (x, y, theta, pan, tilt) as in the paper's Sec. V: metres and radians.
struct RobotConfiguration {
  double x = 0.0, y = 0.0, heading = 0.0;
  double pan = 0.0, tilt = 0.0;
};

struct CameraPoses {
  Pose3 X_WP;   // pivot: the midpoint of the stereo pair, the "view" pose of the NBV code
  Pose3 X_WL;   // left camera
  Pose3 X_WRc;  // right camera
};

Pose3 basePose(const RobotConfiguration& c);  // X_WR
CameraPoses cameraPoses(const CameraMount& mount, const RobotConfiguration& c);
RobotConfiguration configurationOf(const RobotStart& start);

}  // namespace asr
