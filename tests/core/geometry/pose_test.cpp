#include "core/geometry/pose.h"

#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/geometry/quaternion.h"

namespace asr {
namespace {

Pose3 randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  const Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  return makePose(Eigen::Vector3d(u(rng), u(rng), u(rng)), q);
}

TEST(Pose, ComposingWithInverseGivesIdentity) {
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Pose3 X = randomPose(rng);
    EXPECT_TRUE((X * X.inverse()).isApprox(Pose3::Identity(), 1e-12)) << i;
    EXPECT_TRUE((X.inverse() * X).isApprox(Pose3::Identity(), 1e-12)) << i;
  }
}

TEST(Pose, RelativePoseRoundTrips) {
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i) {
    const Pose3 X_WA = randomPose(rng);
    const Pose3 X_WB = randomPose(rng);
    const Pose3 X_AB = relativePose(X_WA, X_WB);
    EXPECT_TRUE((X_WA * X_AB).isApprox(X_WB, 1e-12)) << i;
    // p_W = X_WA * p_A: a point given in A lands where X_WB says B's origin is.
    EXPECT_TRUE((X_WA * X_AB.translation()).isApprox(X_WB.translation(), 1e-12)) << i;
  }
}

TEST(Pose, MakePlanarPose) {
  const Pose3 X = makePlanarPose(1.0, 2.0, M_PI / 2, 0.5);
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(1, 2, 0.5)));
  EXPECT_TRUE((X.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(Pose, OrientationOfHasNonNegativeW) {
  const Pose3 X = makePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(-0.5, 0.5, 0.5, 0.5));
  const Eigen::Quaterniond q = orientationOf(X);
  EXPECT_GE(q.w(), 0.0);
  EXPECT_NEAR(q.w(), 0.5, 1e-12);
  EXPECT_NEAR(q.x(), -0.5, 1e-12);
}

TEST(Pose, IsFinite) {
  EXPECT_TRUE(isFinite(Pose3::Identity()));
  Pose3 X = Pose3::Identity();
  X.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(isFinite(X));
  Pose3 Y = Pose3::Identity();
  Y.linear()(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(isFinite(Y));
}

TEST(Pose, InterpolateEndpointsAndMidpoint) {
  const Pose3 a = makePlanarPose(0.0, 0.0, 0.0);
  const Pose3 b = makePlanarPose(2.0, 4.0, M_PI / 2, 1.0);
  EXPECT_TRUE(interpolate(a, b, 0.0).isApprox(a, 1e-12));
  EXPECT_TRUE(interpolate(a, b, 1.0).isApprox(b, 1e-12));
  const Pose3 mid = interpolate(a, b, 0.5);
  EXPECT_TRUE(mid.translation().isApprox(Eigen::Vector3d(1.0, 2.0, 0.5), 1e-12));
  EXPECT_TRUE(mid.isApprox(makePlanarPose(1.0, 2.0, M_PI / 4, 0.5), 1e-12));
}

TEST(Pose, InterpolateTakesTheShorterArc) {
  // Yaw 170 deg to -170 deg passes through 180, not through 0.
  const Pose3 a = makePlanarPose(0, 0, 170.0 * M_PI / 180);
  const Pose3 b = makePlanarPose(0, 0, -170.0 * M_PI / 180);
  const Pose3 mid = interpolate(a, b, 0.5);
  EXPECT_NEAR(angleBetween(orientationOf(mid), orientationOf(makePlanarPose(0, 0, M_PI))), 0.0,
              1e-12);
}

TEST(Pose, InterpolateRejectsTOutsideUnitInterval) {
  const Pose3 a = Pose3::Identity();
  EXPECT_THROW(interpolate(a, a, -0.1), std::invalid_argument);
  EXPECT_THROW(interpolate(a, a, 1.1), std::invalid_argument);
  EXPECT_THROW(interpolate(a, a, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
}  // namespace asr
