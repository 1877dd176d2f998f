#include "sim/detection/detection_noise.h"

#include <cmath>

namespace asr::sim {

Pose3 perturbPose(const Pose3& X_WO, double position_sigma_m, double orientation_sigma_rad,
                  std::mt19937_64& rng) {
  Pose3 out = X_WO;
  if (position_sigma_m > 0) {
    std::normal_distribution<double> n(0.0, position_sigma_m);
    const double dx = n(rng), dy = n(rng), dz = n(rng);
    out.translation() += Eigen::Vector3d(dx, dy, dz);
  }
  if (orientation_sigma_rad > 0) {
    std::normal_distribution<double> n(0.0, orientation_sigma_rad);
    const double rx = n(rng), ry = n(rng), rz = n(rng);
    const Eigen::Vector3d r(rx, ry, rz);
    if (r.norm() > 0)
      out.linear() = X_WO.linear() * Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  }
  return out;
}

Pose3 falsePositivePose(const Pose3& X_WP, const FrustumParams& f, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> depth_of(f.ncp / 2, 1.2 * f.fcp);
  std::uniform_real_distribution<double> yaw_of(-M_PI, M_PI);
  const double depth = depth_of(rng);
  const double y = unit(rng) * 1.2 * depth * std::tan(f.fovx / 2);
  const double z = unit(rng) * 1.2 * depth * std::tan(f.fovy / 2);
  const double yaw = yaw_of(rng);
  Pose3 X_WO = Pose3::Identity();
  X_WO.translation() = X_WP * Eigen::Vector3d(depth, y, z);
  X_WO.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X_WO;
}

}  // namespace asr::sim
