#pragma once
// PTU pose correction (docs/original-system.md, PTU pose correction): after the base
// has stopped near its goal, pan and tilt are chosen so that the camera pivot's view axis passes
// through the view centre of the goal configuration, the point (ncp + fcp) / 2 ahead of the
// goal's pivot along its view axis. Angles are clamped to the PTU limits.

#include <Eigen/Core>

#include "core/robot/kinematics.h"
#include "core/scenario/scenario.h"
#include "sim/robot/pan_tilt_unit.h"

namespace asr::sim {

// The point the goal configuration's camera pivot looks at, (ncp + fcp) / 2 ahead (world, m).
Eigen::Vector3d viewCentre(const Robot& robot, const RobotConfiguration& goal);

// Pan and tilt from the base pose (x, y, heading) that aim the pivot's view axis at target_W,
// clamped to the PTU limits. A short fixed-point iteration: the pivot sits off the pan and tilt
// axes, so it moves slightly as they turn.
PanTilt aimAt(const Robot& robot, double x, double y, double heading,
              const Eigen::Vector3d& target_W);

}  // namespace asr::sim
