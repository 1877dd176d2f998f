#include "core/robot/kinematics.h"

#include "core/geometry/camera_convention.h"
#include "core/geometry/stereo_frustum.h"

namespace asr {

Pose3 basePose(const RobotConfiguration& c) { return makePlanarPose(c.x, c.y, c.heading); }

CameraPoses cameraPoses(const CameraMount& mount, const RobotConfiguration& c) {
  const Pose3 X_RT = Eigen::Translation3d(mount.ptu_position_R) * panTiltRotation(c.pan, c.tilt);
  CameraPoses out;
  out.X_WP = basePose(c) * X_RT * Eigen::Translation3d(mount.pivot_offset_T);
  const auto [X_WL, X_WRc] = stereoCameraPoses(out.X_WP, mount.stereo_baseline);
  out.X_WL = X_WL;
  out.X_WRc = X_WRc;
  return out;
}

RobotConfiguration configurationOf(const RobotStart& s) {
  return RobotConfiguration{s.x, s.y, s.heading, s.pan, s.tilt};
}

}  // namespace asr
