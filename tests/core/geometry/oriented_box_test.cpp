#include "core/geometry/oriented_box.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"

namespace asr {
namespace {

// A 2 x 1 x 0.5 m table top centred at (3, 4, 0.75), turned 90 deg: its long side runs along
// world y.
OrientedBox turnedTable() {
  return OrientedBox{makePlanarPose(3.0, 4.0, kPi / 2, 0.75), Eigen::Vector3d(2.0, 1.0, 0.5)};
}

TEST(OrientedBox, CornersFollowTheBitOrder) {
  const OrientedBox axis_aligned{Pose3::Identity(), Eigen::Vector3d(2, 4, 6)};
  const auto c = axis_aligned.corners();
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector3d(-1, -2, -3)));
  EXPECT_TRUE(c[1].isApprox(Eigen::Vector3d(1, -2, -3)));
  EXPECT_TRUE(c[2].isApprox(Eigen::Vector3d(-1, 2, -3)));
  EXPECT_TRUE(c[4].isApprox(Eigen::Vector3d(-1, -2, 3)));
  EXPECT_TRUE(c[7].isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(OrientedBox, CornersOfTurnedBox) {
  const auto c = turnedTable().corners();
  // B's x = world y, B's y = world -x.
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector3d(3.5, 3.0, 0.5), 1e-12));
  EXPECT_TRUE(c[7].isApprox(Eigen::Vector3d(2.5, 5.0, 1.0), 1e-12));
  for (const auto& p : c) EXPECT_TRUE(turnedTable().contains(p));
}

TEST(OrientedBox, ContainsUsesTheBoxAxes) {
  const OrientedBox b = turnedTable();
  EXPECT_TRUE(b.contains(Eigen::Vector3d(3.0, 4.0, 0.75)));
  EXPECT_TRUE(b.contains(Eigen::Vector3d(3.0, 4.9, 0.75)));   // along the long side
  EXPECT_FALSE(b.contains(Eigen::Vector3d(3.9, 4.0, 0.75)));  // across the short side
  EXPECT_TRUE(b.contains(Eigen::Vector3d(3.5, 5.0, 1.0)));    // on a corner
  EXPECT_FALSE(b.contains(Eigen::Vector3d(3.0, 4.0, 1.01)));
  EXPECT_FALSE(b.contains(Eigen::Vector3d(3.0, 4.0, 1.0 + 1e-6)));  // beyond the tolerance
  EXPECT_FALSE(b.contains(Eigen::Vector3d(3.0, 5.01, 0.75)));
  EXPECT_FALSE(b.contains(Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 4.0, 0.75)));
}

TEST(OrientedBox, WorldBoundsOfTurnedBox) {
  const Eigen::AlignedBox3d bounds = turnedTable().worldBounds();
  EXPECT_TRUE(bounds.min().isApprox(Eigen::Vector3d(2.5, 3.0, 0.5), 1e-12));
  EXPECT_TRUE(bounds.max().isApprox(Eigen::Vector3d(3.5, 5.0, 1.0), 1e-12));
}

TEST(OrientedBox, WorldBoundsOfDiagonalBoxHoldAllCornersTightly) {
  const OrientedBox b{makePlanarPose(0, 0, kPi / 4), Eigen::Vector3d(2, 2, 1)};
  const Eigen::AlignedBox3d bounds = b.worldBounds();
  const double r = std::sqrt(2.0);
  EXPECT_TRUE(bounds.min().isApprox(Eigen::Vector3d(-r, -r, -0.5), 1e-12));
  EXPECT_TRUE(bounds.max().isApprox(Eigen::Vector3d(r, r, 0.5), 1e-12));
  Eigen::AlignedBox3d from_corners;
  for (const auto& c : b.corners()) from_corners.extend(c);
  EXPECT_TRUE(from_corners.min().isApprox(bounds.min(), 1e-12));
  EXPECT_TRUE(from_corners.max().isApprox(bounds.max(), 1e-12));
}

}  // namespace
}  // namespace asr
