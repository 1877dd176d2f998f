#include "core/geometry/pose.h"

#include <stdexcept>
#include <string>

namespace asr {

Pose3 makePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  Pose3 X = Pose3::Identity();
  X.linear() = orientation.normalized().toRotationMatrix();
  X.translation() = position;
  return X;
}

Pose3 makePlanarPose(double x, double y, double yaw, double z) {
  return makePose(Eigen::Vector3d(x, y, z),
                  Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
}

Pose3 relativePose(const Pose3& X_WA, const Pose3& X_WB) { return X_WA.inverse() * X_WB; }

Eigen::Quaterniond orientationOf(const Pose3& X) {
  Eigen::Quaterniond q(X.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return q;
}

bool isFinite(const Pose3& X) { return X.matrix().allFinite(); }

Pose3 interpolate(const Pose3& a, const Pose3& b, double t) {
  if (!(t >= 0.0 && t <= 1.0)) {
    throw std::invalid_argument("interpolate: t = " + std::to_string(t) + " is outside [0, 1]");
  }
  return makePose((1.0 - t) * a.translation() + t * b.translation(),
                  orientationOf(a).slerp(t, orientationOf(b)));
}

}  // namespace asr
