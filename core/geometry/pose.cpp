#include "core/geometry/pose.h"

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

}  // namespace asr
