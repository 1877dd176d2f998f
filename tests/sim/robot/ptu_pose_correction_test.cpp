#include "sim/robot/ptu_pose_correction.h"

#include <gtest/gtest.h>

#include "core/geometry/camera_convention.h"

namespace asr::sim {
namespace {

// Distance from `point` to the pivot's view axis.
double offAxis(const Robot& robot, const RobotConfiguration& c, const Eigen::Vector3d& point) {
  const Pose3 X_WP = cameraPoses(robot.mount, c).X_WP;
  const Eigen::Vector3d d = point - X_WP.translation();
  return (d - d.dot(viewDirection(X_WP)) * viewDirection(X_WP)).norm();
}

Robot offsetMount() {
  Robot r;
  r.mount.ptu_position_R = Eigen::Vector3d(0.05, -0.02, 1.4);
  r.mount.pivot_offset_T = Eigen::Vector3d(0.03, 0.0, 0.06);  // off both axes
  return r;
}

TEST(PtuPoseCorrection, AtTheGoalItReproducesTheGoalAngles) {
  const Robot robot = offsetMount();
  const RobotConfiguration goal{2.0, 1.0, 0.7, 0.15, -0.4};
  const PanTilt aim = aimAt(robot, goal.x, goal.y, goal.heading, viewCentre(robot, goal));
  EXPECT_NEAR(aim.pan, goal.pan, 1e-6);
  EXPECT_NEAR(aim.tilt, goal.tilt, 1e-6);
}

TEST(PtuPoseCorrection, FromAShiftedBaseTheViewAxisStillPassesThroughTheViewCentre) {
  const Robot robot = offsetMount();
  const RobotConfiguration goal{2.0, 1.0, 0.7, 0.0, -0.4};
  const Eigen::Vector3d centre = viewCentre(robot, goal);
  EXPECT_NEAR((centre - cameraPoses(robot.mount, goal).X_WP.translation()).norm(), 0.95, 1e-9);
  RobotConfiguration reached{2.05, 0.96, 0.75, 0.0, 0.0};
  const PanTilt aim = aimAt(robot, reached.x, reached.y, reached.heading, centre);
  reached.pan = aim.pan;
  reached.tilt = aim.tilt;
  EXPECT_LT(offAxis(robot, reached, centre), 1e-4);
  EXPECT_GT(offAxis(robot, RobotConfiguration{2.05, 0.96, 0.75, goal.pan, goal.tilt}, centre),
            0.01);  // without the correction the view would pass beside it
}

TEST(PtuPoseCorrection, AnglesBeyondTheLimitsAreClamped) {
  const Robot robot = offsetMount();  // pan +-20 deg, tilt -45 .. 25 deg
  const PanTilt behind = aimAt(robot, 0, 0, 0, Eigen::Vector3d(-1.0, 0.5, 1.4));
  EXPECT_DOUBLE_EQ(behind.pan, robot.ptu.pan_max);
  const PanTilt down = aimAt(robot, 0, 0, 0, Eigen::Vector3d(0.2, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(down.tilt, robot.ptu.tilt_min);
}

}  // namespace
}  // namespace asr::sim
