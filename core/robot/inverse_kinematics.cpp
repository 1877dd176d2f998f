#include "core/robot/inverse_kinematics.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"

namespace asr {
namespace {

constexpr double kTolerance = 1e-6;

// The pivot in the panned PTU frame (before the base's heading) for a tilt.
Eigen::Vector3d pivotInPanFrame(const CameraMount& mount, double tilt) {
  return panTiltRotation(0.0, tilt).linear() * mount.pivot_offset_T;
}

}  // namespace

double pivotHeight(const CameraMount& mount, double tilt) {
  return mount.ptu_position_R.z() + pivotInPanFrame(mount, tilt).z();
}

Pose3 reachablePivotPose(const CameraMount& mount, double x, double y, double azimuth,
                         double tilt) {
  Pose3 X = panTiltRotation(azimuth, tilt);
  X.translation() = Eigen::Vector3d(x, y, pivotHeight(mount, tilt));
  return X;
}

std::optional<RobotConfiguration> configurationForView(const CameraMount& mount,
                                                       const PanTiltUnit& ptu, const Pose3& X_WP,
                                                       double current_heading) {
  if (!isFinite(X_WP)) return std::nullopt;
  const Eigen::Vector3d v = viewDirection(X_WP);
  const double tilt = tiltOf(v);
  if (tilt < ptu.tilt_min - kTolerance || tilt > ptu.tilt_max + kTolerance) return std::nullopt;
  const double clamped_tilt = std::clamp(tilt, ptu.tilt_min, ptu.tilt_max);
  const double azimuth = azimuthOf(v);
  // Roll: the realised orientation is panTiltRotation(azimuth, tilt); reject anything else.
  const Eigen::Matrix3d R = panTiltRotation(azimuth, clamped_tilt).linear();
  if ((R - X_WP.linear()).cwiseAbs().maxCoeff() > kTolerance) return std::nullopt;
  if (std::abs(X_WP.translation().z() - pivotHeight(mount, clamped_tilt)) > kTolerance)
    return std::nullopt;

  RobotConfiguration c;
  c.tilt = clamped_tilt;
  c.pan = std::clamp(angleDifference(azimuth, current_heading), ptu.pan_min, ptu.pan_max);
  c.heading = wrapToPi(azimuth - c.pan);
  const Eigen::Vector3d ptu_W =
      Eigen::AngleAxisd(c.heading, Eigen::Vector3d::UnitZ()) * mount.ptu_position_R;
  const Eigen::Vector3d offset_W =
      Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitZ()) * pivotInPanFrame(mount, c.tilt);
  const Eigen::Vector3d base = X_WP.translation() - ptu_W - offset_W;
  c.x = base.x();
  c.y = base.y();
  return c;
}

}  // namespace asr
