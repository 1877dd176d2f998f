// View -> configuration -> view round trips through the forward kinematics.
#include "core/robot/inverse_kinematics.h"

#include <random>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"

namespace asr {
namespace {

TEST(InverseKinematics, RoundTripThroughForwardKinematics) {
  CameraMount mount;
  mount.ptu_position_R = Eigen::Vector3d(0.1, -0.03, 1.4);
  mount.pivot_offset_T = Eigen::Vector3d(0.02, 0.0, 0.06);
  PanTiltUnit ptu;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    RobotConfiguration c{5 * u(rng), 5 * u(rng), kPi * u(rng),
                         ptu.pan_min + (ptu.pan_max - ptu.pan_min) * (u(rng) + 1) / 2,
                         ptu.tilt_min + (ptu.tilt_max - ptu.tilt_min) * (u(rng) + 1) / 2};
    const Pose3 X = cameraPoses(mount, c).X_WP;
    const auto back = configurationForView(mount, ptu, X, c.heading);
    ASSERT_TRUE(back);
    EXPECT_TRUE(cameraPoses(mount, *back).X_WP.isApprox(X, 1e-9));
    // Seeded with its own heading, the IK returns the configuration itself.
    EXPECT_NEAR(back->pan, c.pan, 1e-9);
    EXPECT_NEAR(back->x, c.x, 1e-9);
    EXPECT_NEAR(back->tilt, c.tilt, 1e-9);
  }
}

TEST(InverseKinematics, PanAbsorbsAsMuchAsThePtuAllows) {
  CameraMount mount;
  PanTiltUnit ptu;  // pan +-20 deg
  const Pose3 X = reachablePivotPose(mount, 1, 2, degToRad(90), degToRad(10));
  const auto c = configurationForView(mount, ptu, X, 0.0);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->pan, degToRad(20), 1e-12);
  EXPECT_NEAR(c->heading, degToRad(70), 1e-12);
  EXPECT_NEAR(c->tilt, degToRad(10), 1e-12);
  EXPECT_TRUE(cameraPoses(mount, *c).X_WP.isApprox(X, 1e-12));
  const auto d = configurationForView(mount, ptu, X, degToRad(85));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->pan, degToRad(5), 1e-12);
}

TEST(InverseKinematics, RejectsUnreachableViews) {
  CameraMount mount;
  PanTiltUnit ptu;  // tilt -45 .. 25 deg
  EXPECT_FALSE(
      configurationForView(mount, ptu, reachablePivotPose(mount, 0, 0, 0, degToRad(40)), 0));
  Pose3 high = reachablePivotPose(mount, 0, 0, 0, 0);
  high.translation().z() += 0.1;
  EXPECT_FALSE(configurationForView(mount, ptu, high, 0));
  Pose3 rolled = reachablePivotPose(mount, 0, 0, 0, 0);
  rolled.linear() =
      rolled.linear() * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_FALSE(configurationForView(mount, ptu, rolled, 0));
  EXPECT_NEAR(pivotHeight(mount, 0.0), 1.485, 1e-12);
}

}  // namespace
}  // namespace asr
