#include "sim/detection/detection_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/camera_convention.h"

namespace asr::sim {
namespace {

TEST(DetectionNoise, PoseNoiseHasTheConfiguredSpread) {
  std::mt19937_64 rng(42);
  const Pose3 X_WO = makePlanarPose(2, 1, 0.5, 0.8);
  const double sp = 0.01, so = 0.03;
  const int n = 4000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  double angle_sq = 0;
  for (int i = 0; i < n; ++i) {
    const Pose3 noisy = perturbPose(X_WO, sp, so, rng);
    const Eigen::Vector3d d = noisy.translation() - X_WO.translation();
    sum += d;
    sq += d.cwiseProduct(d);
    angle_sq += std::pow(Eigen::AngleAxisd(X_WO.linear().transpose() * noisy.linear()).angle(), 2);
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sum[a] / n, 0.0, 4 * sp / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sq[a] / n), sp, 0.05 * sp);
  }
  // The rotation vector has three N(0, so) components: E[angle^2] = 3 so^2.
  EXPECT_NEAR(angle_sq / n, 3 * so * so, 0.08 * 3 * so * so);
}

TEST(DetectionNoise, ZeroSpreadKeepsThePoseAndTheGenerator) {
  std::mt19937_64 rng(1), untouched(1);
  const Pose3 X_WO = makePlanarPose(2, 1, 0.5, 0.8);
  EXPECT_TRUE(perturbPose(X_WO, 0, 0, rng).isApprox(X_WO));
  EXPECT_EQ(rng(), untouched());
}

TEST(DetectionNoise, FalsePositivesLieAroundTheView) {
  std::mt19937_64 rng(3);
  const Pose3 X_WP = lookAt({1, 1, 1.4}, {2, 1, 1.0});
  const FrustumParams f;
  int inside = 0;
  const Frustum frustum(X_WP, f);
  for (int i = 0; i < 1000; ++i) {
    const Pose3 X_WO = falsePositivePose(X_WP, f, rng);
    const Eigen::Vector3d p_P = X_WP.inverse() * X_WO.translation();
    EXPECT_GE(p_P.x(), f.ncp / 2);
    EXPECT_LE(p_P.x(), 1.2 * f.fcp);
    EXPECT_LE(std::abs(p_P.y()), 1.2 * p_P.x() * std::tan(f.fovx / 2) + 1e-9);
    EXPECT_NEAR(X_WO.linear()(2, 2), 1.0, 1e-12);  // upright, only a yaw
    inside += frustum.contains(X_WO.translation());
  }
  EXPECT_GT(inside, 300);  // most inside, some outside (paper Fig. 7, 4)
  EXPECT_LT(inside, 900);
}

}  // namespace
}  // namespace asr::sim
