#include "sim/robot/ptu_pose_correction.h"

#include <algorithm>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"

namespace asr::sim {

Eigen::Vector3d viewCentre(const Robot& robot, const RobotConfiguration& goal) {
  const Pose3 X_WP = cameraPoses(robot.mount, goal).X_WP;
  return X_WP.translation() + viewDirection(X_WP) * (robot.frustum.ncp + robot.frustum.fcp) / 2;
}

PanTilt aimAt(const Robot& robot, double x, double y, double heading,
              const Eigen::Vector3d& target_W) {
  constexpr int kIterations = 8;  // the pivot offset is centimetres against ~1 m: converges fast
  RobotConfiguration c{x, y, heading, 0.0, 0.0};
  for (int i = 0; i < kIterations; ++i) {
    const Eigen::Vector3d d = target_W - cameraPoses(robot.mount, c).X_WP.translation();
    c.pan = angleDifference(azimuthOf(d), heading);
    c.tilt = tiltOf(d);
  }
  return PanTilt{std::clamp(c.pan, robot.ptu.pan_min, robot.ptu.pan_max),
                 std::clamp(c.tilt, robot.ptu.tilt_min, robot.ptu.tilt_max)};
}

}  // namespace asr::sim
