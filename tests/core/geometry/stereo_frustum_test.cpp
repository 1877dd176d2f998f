#include "core/geometry/stereo_frustum.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"

namespace asr {
namespace {

const FrustumParams kDefault{};
constexpr double kBaseline = 0.153;  // the original rig's

TEST(StereoMode, ParseAndPrintRoundTrip) {
  for (StereoMode m : {StereoMode::Both, StereoMode::Either, StereoMode::Left, StereoMode::Right}) {
    EXPECT_EQ(parseStereoMode(toString(m)), m);
  }
  EXPECT_EQ(parseStereoMode("both"), StereoMode::Both);
  EXPECT_EQ(parseStereoMode("either"), StereoMode::Either);
  EXPECT_STREQ(toString(StereoMode::Left), "left");
  EXPECT_STREQ(toString(StereoMode::Right), "right");
  EXPECT_THROW(parseStereoMode("union"), std::invalid_argument);
  EXPECT_THROW(parseStereoMode(""), std::invalid_argument);
  EXPECT_THROW(parseStereoMode("Both"), std::invalid_argument);
}

TEST(StereoCameraPoses, LeftIsAtPlusYOfThePivot) {
  const Pose3 X_WP = makePlanarPose(1.0, 2.0, kPi / 2, 1.3);  // pivot y axis = world -x
  const auto [X_WL, X_WR] = stereoCameraPoses(X_WP, 0.2);
  EXPECT_TRUE(X_WL.translation().isApprox(Eigen::Vector3d(0.9, 2.0, 1.3), 1e-12));
  EXPECT_TRUE(X_WR.translation().isApprox(Eigen::Vector3d(1.1, 2.0, 1.3), 1e-12));
  EXPECT_TRUE(X_WL.linear().isApprox(X_WP.linear()));
  EXPECT_TRUE(X_WR.linear().isApprox(X_WP.linear()));
  const Eigen::Vector3d l_P = X_WP.inverse() * X_WL.translation();
  EXPECT_TRUE(l_P.isApprox(Eigen::Vector3d(0, 0.1, 0), 1e-12));
  EXPECT_THROW(stereoCameraPoses(X_WP, -0.1), std::invalid_argument);
  EXPECT_THROW(stereoCameraPoses(X_WP, std::nan("")), std::invalid_argument);
}

TEST(StereoFrustum, FrustumsSitAtTheCameraPoses) {
  const Pose3 X_WP = makePlanarPose(0.5, 0.5, 0.3, 1.2);
  const StereoFrustum s(X_WP, kBaseline, kDefault);
  const auto [X_WL, X_WR] = stereoCameraPoses(X_WP, kBaseline);
  EXPECT_TRUE(s.left().pose().isApprox(X_WL));
  EXPECT_TRUE(s.right().pose().isApprox(X_WR));
  EXPECT_EQ(s.left().params().fovx, kDefault.fovx);
}

TEST(StereoFrustum, PointSeenOnlyByTheLeftCamera) {
  const StereoFrustum s(Pose3::Identity(), kBaseline, kDefault);
  // At 0.5 m depth the left camera (y = +0.0765) sees y up to 0.0765 + 0.134; the right camera
  // (y = -0.0765) only up to -0.0765 + 0.134 = 0.0575.
  const Eigen::Vector3d p(0.5, 0.15, 0.0);
  ASSERT_TRUE(s.left().contains(p));
  ASSERT_FALSE(s.right().contains(p));
  EXPECT_TRUE(s.contains(p, StereoMode::Left));
  EXPECT_TRUE(s.contains(p, StereoMode::Either));
  EXPECT_FALSE(s.contains(p, StereoMode::Both));
  EXPECT_FALSE(s.contains(p, StereoMode::Right));
  EXPECT_FALSE(s.contains(p));  // Both is the default
}

TEST(StereoFrustum, PointSeenOnlyByTheRightCamera) {
  const StereoFrustum s(Pose3::Identity(), kBaseline, kDefault);
  const Eigen::Vector3d p(0.5, -0.15, 0.0);
  EXPECT_TRUE(s.contains(p, StereoMode::Right));
  EXPECT_TRUE(s.contains(p, StereoMode::Either));
  EXPECT_FALSE(s.contains(p, StereoMode::Left));
  EXPECT_FALSE(s.contains(p, StereoMode::Both));
}

TEST(StereoFrustum, CentralPointInAllModesFarOffPointInNone) {
  const StereoFrustum s(makePlanarPose(1, 1, -0.4, 1.0), kBaseline, kDefault);
  const Eigen::Vector3d ahead = makePlanarPose(1, 1, -0.4, 1.0) * Eigen::Vector3d(1.0, 0, 0);
  const Eigen::Vector3d behind = makePlanarPose(1, 1, -0.4, 1.0) * Eigen::Vector3d(-1.0, 0, 0);
  for (StereoMode m : {StereoMode::Both, StereoMode::Either, StereoMode::Left, StereoMode::Right}) {
    EXPECT_TRUE(s.contains(ahead, m)) << toString(m);
    EXPECT_FALSE(s.contains(behind, m)) << toString(m);
  }
}

TEST(StereoFrustum, ConstructorValidates) {
  EXPECT_THROW(StereoFrustum(Pose3::Identity(), -1.0, kDefault), std::invalid_argument);
  FrustumParams bad;
  bad.ncp = -0.1;
  EXPECT_THROW(StereoFrustum(Pose3::Identity(), kBaseline, bad), std::invalid_argument);
}

}  // namespace
}  // namespace asr
