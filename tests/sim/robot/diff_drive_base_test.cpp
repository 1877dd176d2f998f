#include "sim/robot/diff_drive_base.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace asr::sim {
namespace {

Robot testRobot() {
  Robot r;
  r.wheel_base = 0.5;
  r.max_linear_speed = 0.5;
  r.max_angular_speed = 1.0;
  r.max_linear_accel = 0.5;
  r.max_angular_accel = 2.0;
  return r;
}

TEST(DiffDriveBase, AcceleratesAtItsLimitUpToTopSpeed) {
  DiffDriveBase base(testRobot(), BaseState{});
  base.step(10.0, 0.0, 0.1);
  EXPECT_NEAR(base.state().v, 0.05, 1e-12);  // 0.5 m/s^2 * 0.1 s
  for (int i = 0; i < 100; ++i) base.step(10.0, 0.0, 0.1);
  EXPECT_NEAR(base.state().v, 0.5, 1e-12);
  EXPECT_NEAR(base.state().y, 0.0, 1e-12);
  EXPECT_GT(base.state().x, 0.0);
}

TEST(DiffDriveBase, StraightDriveCoversTheIntegratedDistance) {
  DiffDriveBase base(testRobot(), BaseState{1.0, 2.0, M_PI / 2});
  for (int i = 0; i < 20; ++i) base.step(0.5, 0.0, 0.05);  // ramp: 0.025 .. 0.5 m/s
  double expected = 0;
  for (int i = 1; i <= 20; ++i) expected += 0.025 * i * 0.05;
  EXPECT_NEAR(base.state().x, 1.0, 1e-12);
  EXPECT_NEAR(base.state().y, 2.0 + expected, 1e-12);
}

TEST(DiffDriveBase, ArcsAreIntegratedExactly) {
  Robot r = testRobot();
  r.max_linear_accel = r.max_angular_accel = 1e6;  // reach the command at once
  DiffDriveBase base(r, BaseState{});
  // v = 0.2, w = 0.4: a circle of radius 0.5 around (0, 0.5); a quarter turn takes pi/2 / 0.4 s.
  const int steps = 100;
  const double dt = (M_PI / 2 / 0.4) / steps;
  for (int i = 0; i < steps; ++i) base.step(0.2, 0.4, dt);
  EXPECT_NEAR(base.state().x, 0.5, 1e-9);
  EXPECT_NEAR(base.state().y, 0.5, 1e-9);
  EXPECT_NEAR(base.state().heading, M_PI / 2, 1e-9);
}

TEST(DiffDriveBase, NeitherWheelExceedsTheTopSpeedWhileTurning) {
  Robot r = testRobot();
  r.max_linear_accel = r.max_angular_accel = 1e6;
  DiffDriveBase base(r, BaseState{});
  base.step(0.5, 1.0, 0.05);
  const double half = r.wheel_base / 2;
  EXPECT_NEAR(base.state().w, 1.0, 1e-12);
  EXPECT_NEAR(base.state().v + base.state().w * half, r.max_linear_speed, 1e-12);
  base.step(0.5, -5.0, 0.05);  // turn rate clamped to its own limit first
  EXPECT_NEAR(base.state().w, -1.0, 1e-12);
  EXPECT_LE(std::abs(base.state().v) + std::abs(base.state().w) * half, r.max_linear_speed + 1e-12);
}

TEST(DiffDriveBase, TurnsInPlaceAtTheAngularAccelerationLimit) {
  DiffDriveBase base(testRobot(), BaseState{0, 0, 3.0});
  base.step(0.0, 1.0, 0.1);
  EXPECT_NEAR(base.state().w, 0.2, 1e-12);
  EXPECT_NEAR(base.state().heading, 3.02, 1e-12);
  for (int i = 0; i < 20; ++i) base.step(0.0, 1.0, 0.1);
  EXPECT_GT(base.state().heading, -M_PI);  // wrapped into (-pi, pi]
  EXPECT_LT(base.state().heading, 0.0);
  EXPECT_EQ(base.state().x, 0.0);
  EXPECT_EQ(base.state().y, 0.0);
}

TEST(DiffDriveBase, RejectsBadLimitsAndSteps) {
  Robot r = testRobot();
  r.wheel_base = 0;
  EXPECT_THROW(DiffDriveBase(r, BaseState{}), std::invalid_argument);
  DiffDriveBase base(testRobot(), BaseState{});
  EXPECT_THROW(base.step(0.1, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
