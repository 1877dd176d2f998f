#include "sim/navigation/path_follower.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angles.h"

namespace asr::sim {
namespace {

Robot testRobot() {
  Robot r;
  r.wheel_base = 0.45;
  r.max_linear_speed = 0.5;
  r.max_angular_speed = 1.0;
  r.max_linear_accel = 0.5;
  r.max_angular_accel = 1.5;
  return r;
}

const BodyCheck kFree = [](double, double) { return false; };

TEST(PathFollower, DrivesAnLShapedPathAndStopsWithinTheTolerances) {
  DiffDriveBase base(testRobot(), BaseState{0, 0, 0});
  FollowerOptions o;
  std::vector<Eigen::Vector2d> trace;
  const FollowResult r =
      PathFollower(o).follow(base, {{0, 0}, {2, 0}, {2, 1.5}}, M_PI, kFree, trace);
  ASSERT_EQ(r.status, FollowStatus::Reached);
  EXPECT_LE(std::hypot(base.state().x - 2, base.state().y - 1.5), o.goal_tolerance_m);
  EXPECT_LE(std::abs(angleDifference(base.state().heading, M_PI)), o.goal_tolerance_rad);
  EXPECT_TRUE(base.stopped());
  EXPECT_NEAR(r.distance_m, 3.5, 0.1);
  // 3.5 m at 0.5 m/s plus two turns of 90 deg at up to 1 rad/s, plus accelerating and braking.
  EXPECT_GT(r.duration_s, 3.5 / 0.5 + M_PI);
  EXPECT_LT(r.duration_s, 20.0);
  ASSERT_GE(trace.size(), 50u);
  for (const auto& p : trace) {  // never far from the path's two legs
    const double off = std::min(std::abs(p.y()) + std::max(0.0, p.x() - 2.0),
                                std::abs(p.x() - 2.0) + std::max(0.0, -p.y()));
    EXPECT_LT(off, 0.1) << p.transpose();
  }
}

TEST(PathFollower, StopsBeforeACollisionAndReportsBlocked) {
  DiffDriveBase base(testRobot(), BaseState{0, 0, 0});
  std::vector<Eigen::Vector2d> trace;
  const BodyCheck wall_at_1 = [](double x, double) { return x > 1.0; };
  const FollowResult r =
      PathFollower(FollowerOptions{}).follow(base, {{0, 0}, {3, 0}}, 0, wall_at_1, trace);
  EXPECT_EQ(r.status, FollowStatus::Blocked);
  EXPECT_LE(base.state().x, 1.0);
  EXPECT_GT(base.state().x, 0.9);
  EXPECT_TRUE(base.stopped());
  for (const auto& p : trace) EXPECT_LE(p.x(), 1.0);
}

TEST(PathFollower, GivesUpAfterTheMaximumTime) {
  DiffDriveBase base(testRobot(), BaseState{0, 0, 0});
  FollowerOptions o;
  o.max_time_s = 2.0;
  std::vector<Eigen::Vector2d> trace;
  const FollowResult r = PathFollower(o).follow(base, {{0, 0}, {5, 0}}, 0, kFree, trace);
  EXPECT_EQ(r.status, FollowStatus::TimedOut);
  EXPECT_NEAR(r.duration_s, 2.0, 1e-9);
}

TEST(PathFollower, TurnsInPlaceWhenAlreadyAtTheGoal) {
  DiffDriveBase base(testRobot(), BaseState{1, 1, 0});
  std::vector<Eigen::Vector2d> trace;
  const FollowResult r =
      PathFollower(FollowerOptions{}).follow(base, {{1, 1}, {1, 1}}, -M_PI / 2, kFree, trace);
  ASSERT_EQ(r.status, FollowStatus::Reached);
  EXPECT_EQ(r.distance_m, 0.0);
  EXPECT_NEAR(base.state().heading, -M_PI / 2, FollowerOptions{}.goal_tolerance_rad);
  EXPECT_GT(r.duration_s, M_PI / 2 / 1.0);
}

}  // namespace
}  // namespace asr::sim
