#include "core/geometry/camera_convention.h"

#include <cmath>
#include <stdexcept>

#include "core/geometry/angles.h"

namespace asr {
namespace {

// |sin| of the angle between view and up below which `up` cannot fix the roll reliably.
constexpr double kParallelTolerance = 1e-6;

}  // namespace

Eigen::Vector3d viewDirection(const Pose3& X_WC) { return X_WC.linear().col(0); }

Pose3 lookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
             const Eigen::Vector3d& up_W) {
  if (!eye_W.allFinite() || !target_W.allFinite() || !up_W.allFinite()) {
    throw std::invalid_argument("lookAt: eye, target and up must be finite");
  }
  const Eigen::Vector3d forward = target_W - eye_W;
  if (forward.squaredNorm() == 0.0) {
    throw std::invalid_argument("lookAt: eye and target coincide, the view direction is undefined");
  }
  if (up_W.squaredNorm() == 0.0) throw std::invalid_argument("lookAt: up is the zero vector");

  const Eigen::Vector3d x = forward.normalized();
  // y (left) = up x view, which is horizontal-left for a level camera.
  Eigen::Vector3d y = up_W.normalized().cross(x);
  if (y.norm() < kParallelTolerance) {
    Eigen::Index axis = 0;
    x.cwiseAbs().minCoeff(&axis);  // first index on ties
    y = Eigen::Vector3d::Unit(axis).cross(x);
  }
  y.normalize();
  Pose3 X_WC = Pose3::Identity();
  X_WC.linear().col(0) = x;
  X_WC.linear().col(1) = y;
  X_WC.linear().col(2) = x.cross(y);
  X_WC.translation() = eye_W;
  return X_WC;
}

Eigen::Matrix3d R_CO_optical() {
  Eigen::Matrix3d R_CO;
  R_CO << 0, 0, 1,  //
      -1, 0, 0,     //
      0, -1, 0;
  return R_CO;
}

Pose3 toOpticalFrame(const Pose3& X_WC) {
  Pose3 X_WO = X_WC;
  X_WO.linear() = X_WC.linear() * R_CO_optical();
  return X_WO;
}

Pose3 fromOpticalFrame(const Pose3& X_WO) {
  Pose3 X_WC = X_WO;
  X_WC.linear() = X_WO.linear() * R_CO_optical().transpose();
  return X_WC;
}

Pose3 panTiltRotation(double pan, double tilt) {
  Pose3 X = Pose3::Identity();
  X.linear() = (Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return X;
}

double tiltOf(const Eigen::Vector3d& view_dir) {
  return std::atan2(view_dir.z(), view_dir.head<2>().norm());
}

double azimuthOf(const Eigen::Vector3d& view_dir) {
  return wrapToPi(std::atan2(view_dir.y(), view_dir.x()));  // atan2(-0, -1) is -pi
}

}  // namespace asr
