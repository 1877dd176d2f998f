#include "core/robot/kinematics.h"

#include <gtest/gtest.h>

#include "core/geometry/camera_convention.h"

namespace asr {
namespace {

CameraMount mount() {
  CameraMount m;
  m.ptu_position_R = Eigen::Vector3d(0.1, 0.0, 1.4);
  m.pivot_offset_T = Eigen::Vector3d(0.0, 0.0, 0.05);
  m.stereo_baseline = 0.2;
  return m;
}

TEST(Kinematics, NeutralPtuLooksAlongTheBaseHeading) {
  const RobotConfiguration c{1.0, 2.0, M_PI / 2, 0.0, 0.0};
  const CameraPoses cams = cameraPoses(mount(), c);
  // The axes are 0.1 m in front of the base centre; the heading turns that to +y.
  EXPECT_TRUE(cams.X_WP.translation().isApprox(Eigen::Vector3d(1.0, 2.1, 1.45), 1e-12));
  EXPECT_TRUE(viewDirection(cams.X_WP).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // The left camera is on the left of the view direction (+y of the pivot = world -x here).
  EXPECT_TRUE(cams.X_WL.translation().isApprox(Eigen::Vector3d(0.9, 2.1, 1.45), 1e-12));
  EXPECT_TRUE(cams.X_WRc.translation().isApprox(Eigen::Vector3d(1.1, 2.1, 1.45), 1e-12));
}

TEST(Kinematics, PanTurnsLeftAndTiltLooksUp) {
  const CameraPoses panned = cameraPoses(mount(), {0, 0, 0, 0.3, 0});
  EXPECT_NEAR(azimuthOf(viewDirection(panned.X_WP)), 0.3, 1e-12);
  const CameraPoses tilted = cameraPoses(mount(), {0, 0, 0, 0, -0.5});
  EXPECT_NEAR(tiltOf(viewDirection(tilted.X_WP)), -0.5, 1e-12);
  // Tilting down about the axes moves the pivot (above the axes) forwards.
  EXPECT_GT(tilted.X_WP.translation().x(), 0.1);
}

TEST(Kinematics, ConfigurationOfStartCopiesEveryField) {
  const RobotStart s{1, 2, 3, 0.1, -0.2};
  const RobotConfiguration c = configurationOf(s);
  EXPECT_EQ(c.x, 1);
  EXPECT_EQ(c.y, 2);
  EXPECT_EQ(c.heading, 3);
  EXPECT_EQ(c.pan, 0.1);
  EXPECT_EQ(c.tilt, -0.2);
}

}  // namespace
}  // namespace asr
