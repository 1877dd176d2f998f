#include "core/geometry/camera_convention.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"

namespace asr {
namespace {

void expectRotation(const Eigen::Matrix3d& R) {
  EXPECT_TRUE((R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(ViewDirection, IsTheXColumn) {
  EXPECT_TRUE(viewDirection(Pose3::Identity()).isApprox(Eigen::Vector3d::UnitX()));
  const Pose3 X = makePlanarPose(1, 2, kPi / 2);
  EXPECT_TRUE(viewDirection(X).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(LookAt, LooksTowardTheTargetWithZUp) {
  const Eigen::Vector3d eye(1, 1, 1.5);
  const Eigen::Vector3d target(3, 2, 0.5);
  const Pose3 X_WC = lookAt(eye, target);
  expectRotation(X_WC.linear());
  EXPECT_TRUE(X_WC.translation().isApprox(eye));
  EXPECT_TRUE(viewDirection(X_WC).isApprox((target - eye).normalized(), 1e-12));
  const Eigen::Vector3d z = X_WC.linear().col(2);
  EXPECT_GT(z.z(), 0.8);                              // roughly up
  EXPECT_NEAR(X_WC.linear().col(1).z(), 0.0, 1e-12);  // no roll: y stays horizontal
  // The target is straight ahead in C.
  const Eigen::Vector3d p_C = X_WC.inverse() * target;
  EXPECT_NEAR(p_C.y(), 0.0, 1e-12);
  EXPECT_NEAR(p_C.z(), 0.0, 1e-12);
  EXPECT_NEAR(p_C.x(), (target - eye).norm(), 1e-12);
}

TEST(LookAt, LevelViewAlongWorldXIsIdentityRotation) {
  const Pose3 X_WC = lookAt(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(5, 0, 1));
  EXPECT_TRUE(X_WC.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(LookAt, ViewParallelToUpPicksAnotherUp) {
  const Pose3 down = lookAt(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, 0));
  expectRotation(down.linear());
  EXPECT_TRUE(viewDirection(down).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(down.linear().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));  // documented
  const Pose3 up = lookAt(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 2));
  expectRotation(up.linear());
  EXPECT_TRUE(viewDirection(up).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(LookAt, RejectsDegenerateInput) {
  const Eigen::Vector3d p(1, 2, 3);
  EXPECT_THROW(lookAt(p, p), std::invalid_argument);
  EXPECT_THROW(lookAt(p, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(lookAt(p, Eigen::Vector3d(std::nan(""), 0, 0)), std::invalid_argument);
}

TEST(OpticalFrame, AxesMapAsDocumented) {
  const Eigen::Matrix3d R_CO = R_CO_optical();
  expectRotation(R_CO);
  EXPECT_TRUE((R_CO * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));   // forward
  EXPECT_TRUE((R_CO * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));  // right
  EXPECT_TRUE((R_CO * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));  // down
}

TEST(OpticalFrame, ToOpticalMapsViewAxisToOpticalZ) {
  const Pose3 X_WC = lookAt(Eigen::Vector3d(1, 0, 1.2), Eigen::Vector3d(2, 3, 0.4));
  const Pose3 X_WO = toOpticalFrame(X_WC);
  expectRotation(X_WO.linear());
  EXPECT_TRUE(X_WO.translation().isApprox(X_WC.translation()));
  EXPECT_TRUE(X_WO.linear().col(2).isApprox(viewDirection(X_WC), 1e-12));
  EXPECT_TRUE(X_WO.linear().col(0).isApprox(-X_WC.linear().col(1), 1e-12));  // right = -left
  EXPECT_TRUE(X_WO.linear().col(1).isApprox(-X_WC.linear().col(2), 1e-12));  // down = -up
  EXPECT_TRUE(fromOpticalFrame(X_WO).isApprox(X_WC, 1e-12));
  // A point ahead and to the left in C is ahead and at negative optical x.
  const Eigen::Vector3d p_W = X_WC * Eigen::Vector3d(2.0, 0.5, 0.0);
  const Eigen::Vector3d p_O = X_WO.inverse() * p_W;
  EXPECT_TRUE(p_O.isApprox(Eigen::Vector3d(-0.5, 0.0, 2.0), 1e-12));
}

TEST(PanTilt, PositiveTiltLooksUp) {
  const Eigen::Vector3d v = viewDirection(panTiltRotation(0.0, degToRad(10)));
  EXPECT_GT(v.z(), 0.0);
  EXPECT_NEAR(v.z(), std::sin(degToRad(10)), 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
}

TEST(PanTilt, PositivePanLooksLeft) {
  const Eigen::Vector3d v = viewDirection(panTiltRotation(degToRad(10), 0.0));
  EXPECT_GT(v.y(), 0.0);
  EXPECT_NEAR(v.y(), std::sin(degToRad(10)), 1e-12);
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
}

TEST(PanTilt, TiltIsAboutThePannedAxisAndKeepsNoRoll) {
  const double pan = degToRad(90), tilt = degToRad(30);
  const Pose3 X = panTiltRotation(pan, tilt);
  expectRotation(X.linear());
  EXPECT_TRUE(X.translation().isZero());
  EXPECT_TRUE(
      viewDirection(X).isApprox(Eigen::Vector3d(0.0, std::cos(tilt), std::sin(tilt)), 1e-12));
  EXPECT_NEAR(X.linear().col(1).z(), 0.0, 1e-12);  // y (left) stays horizontal
  EXPECT_GT(X.linear().col(2).z(), 0.0);           // z still points up-ish
}

TEST(PanTilt, TiltOfAndAzimuthOfRoundTrip) {
  for (double pan : {-170.0, -60.0, -20.0, 0.0, 15.0, 90.0, 179.0}) {
    for (double tilt : {-80.0, -45.0, 0.0, 25.0, 60.0}) {
      const Eigen::Vector3d v = viewDirection(panTiltRotation(degToRad(pan), degToRad(tilt)));
      EXPECT_NEAR(tiltOf(v), degToRad(tilt), 1e-12) << pan << " " << tilt;
      EXPECT_NEAR(azimuthOf(v), degToRad(pan), 1e-12) << pan << " " << tilt;
    }
  }
}

TEST(PanTilt, TiltOfAndAzimuthOfAreScaleInvariant) {
  EXPECT_NEAR(tiltOf(Eigen::Vector3d(3, 0, 3)), kPi / 4, 1e-12);
  EXPECT_NEAR(tiltOf(Eigen::Vector3d(0, 0, -2)), -kPi / 2, 1e-12);
  EXPECT_NEAR(azimuthOf(Eigen::Vector3d(0, 5, 1)), kPi / 2, 1e-12);
  EXPECT_EQ(azimuthOf(Eigen::Vector3d(-1, -0.0, 0)), kPi);
}

}  // namespace
}  // namespace asr
