#include "sim/detection/detection_noise.h"

#include <cmath>

#include "core/common/random.h"

namespace asr::sim {

Pose3 perturbPose(const Pose3& X_WO, double position_sigma_m, double orientation_sigma_rad,
                  std::mt19937_64& rng) {
  Pose3 out = X_WO;
  if (position_sigma_m > 0) {
    const double dx = normal(rng, 0.0, position_sigma_m);
    const double dy = normal(rng, 0.0, position_sigma_m);
    const double dz = normal(rng, 0.0, position_sigma_m);
    out.translation() += Eigen::Vector3d(dx, dy, dz);
  }
  if (orientation_sigma_rad > 0) {
    const double rx = normal(rng, 0.0, orientation_sigma_rad);
    const double ry = normal(rng, 0.0, orientation_sigma_rad);
    const double rz = normal(rng, 0.0, orientation_sigma_rad);
    const Eigen::Vector3d r(rx, ry, rz);
    if (r.norm() > 0)
      out.linear() = X_WO.linear() * Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  }
  return out;
}

Pose3 falsePositivePose(const Pose3& X_WP, const FrustumParams& f, std::mt19937_64& rng) {
  const double depth = uniform(rng, f.ncp / 2, 1.2 * f.fcp);
  const double y = uniform(rng, -1.0, 1.0) * 1.2 * depth * std::tan(f.fovx / 2);
  const double z = uniform(rng, -1.0, 1.0) * 1.2 * depth * std::tan(f.fovy / 2);
  const double yaw = uniform(rng, -M_PI, M_PI);
  Pose3 X_WO = Pose3::Identity();
  X_WO.translation() = X_WP * Eigen::Vector3d(depth, y, z);
  X_WO.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X_WO;
}

}  // namespace asr::sim
