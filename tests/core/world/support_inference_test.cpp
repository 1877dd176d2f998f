// Furniture inferred from object boxes in the world (core/world/support_inference.h): places
// by footprint distance, levels by stacking, a table per single level, a shelf per stack.
#include "core/world/support_inference.h"

#include <gtest/gtest.h>

namespace asr {
namespace {

Eigen::AlignedBox3d box(double x, double y, double base, double size = 0.1) {
  return Eigen::AlignedBox3d(Eigen::Vector3d(x - size / 2, y - size / 2, base),
                             Eigen::Vector3d(x + size / 2, y + size / 2, base + size));
}

TEST(SupportInference, WorldBoxIsAroundTheTurnedCorners) {
  const Eigen::AlignedBox3d b_O(Eigen::Vector3d(0, -0.1, 0), Eigen::Vector3d(0.2, 0.1, 0.05));
  const Eigen::AlignedBox3d b_W = worldBox(b_O, makePlanarPose(1, 2, M_PI / 2, 0.5));
  EXPECT_TRUE(b_W.min().isApprox(Eigen::Vector3d(0.9, 2.0, 0.5)));
  EXPECT_TRUE(b_W.max().isApprox(Eigen::Vector3d(1.1, 2.2, 0.55)));
}

TEST(SupportInference, OneLevelIsATableUnderTheLowestBase) {
  const auto f = inferSupports({box(0, 0, 0.75), box(0.2, 0.1, 0.76), box(0.1, -0.1, 0.74)});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, FurnitureKind::Table);
  EXPECT_EQ(f[0].name, "table_1");
  EXPECT_NEAR(f[0].size.z(), 0.738, 1e-12);
  // the footprints' extent (x -0.05 .. 0.25, y -0.15 .. 0.15) plus 5 cm, at least 0.4 m
  EXPECT_NEAR(f[0].size.x(), 0.4, 1e-12);
  EXPECT_NEAR(f[0].size.y(), 0.4, 1e-12);
  EXPECT_TRUE(f[0].X_WF.translation().isApprox(Eigen::Vector3d(0.1, 0, 0)));
}

TEST(SupportInference, PlacesFartherThanTheGapGetTheirOwnFurniture) {
  // footprints 0.35 m apart: two places; 0.25 m apart: one
  EXPECT_EQ(inferSupports({box(0, 0, 0.75), box(0.45, 0, 0.75)}).size(), 2u);
  EXPECT_EQ(inferSupports({box(0, 0, 0.75), box(0.35, 0, 0.75)}).size(), 1u);
}

TEST(SupportInference, StackedGroupsMakeAShelfOpeningTowardsTheOtherPlaces) {
  // a stack at (3, 0): bases 0.5 and 0.9 (above the lower tops at 0.6); a table at (0, 0)
  const auto f =
      inferSupports({box(0, 0, 0.75), box(3, 0, 0.5), box(3.05, 0.05, 0.52), box(3, 0, 0.9)});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].kind, FurnitureKind::Shelf);
  EXPECT_EQ(f[1].name, "shelf_1");
  ASSERT_EQ(f[1].shelf_levels.size(), 2u);
  EXPECT_NEAR(f[1].shelf_levels[0], 0.498, 1e-12);
  EXPECT_NEAR(f[1].shelf_levels[1], 0.898, 1e-12);
  EXPECT_NEAR(f[1].size.z(), 1.05, 1e-12);  // top 1.0 + 5 cm
  const Eigen::Vector3d opening = f[1].X_WF.linear() * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(opening.isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12)) << opening.transpose();
}

TEST(SupportInference, ObjectsBesideEachOtherAtDifferentHeightsShareALevel) {
  // a plate standing in a rack reaches above the cup beside it: one level, a table under both
  const Eigen::AlignedBox3d plate(Eigen::Vector3d(0, 0, 0.76), Eigen::Vector3d(0.02, 0.2, 0.98));
  const auto f = inferSupports({box(0.1, 0.1, 0.74), plate, box(0.05, 0.15, 0.78)});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, FurnitureKind::Table);
  EXPECT_NEAR(f[0].size.z(), 0.738, 1e-12);
}

// A marker held 11 cm above the table (a dish rack's side): a rack stands on the table around
// the place's objects, up to the held marker's top; 3 cm above (recording noise) needs none.
TEST(SupportInference, ObjectsHeldAboveTheTableGetARackAroundThePlace) {
  const Eigen::AlignedBox3d plate(Eigen::Vector3d(0, 0, 0.76), Eigen::Vector3d(0.02, 0.2, 0.98));
  const auto f = inferSupports({box(0.1, 0.1, 0.74), plate, box(0.05, 0.15, 0.85)});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].kind, FurnitureKind::Table);
  EXPECT_EQ(f[1].kind, FurnitureKind::Rack);
  EXPECT_EQ(f[1].name, "rack_1");
  // on the table top, around x 0 .. 0.15 and y 0 .. 0.2 with 1 cm margin and 1 cm bars
  EXPECT_NEAR(f[1].X_WF.translation().z(), 0.738, 1e-12);
  EXPECT_NEAR(f[1].size.x(), 0.15 + 0.04, 1e-12);
  EXPECT_NEAR(f[1].size.y(), 0.2 + 0.04, 1e-12);
  EXPECT_NEAR(f[1].size.z(), 0.95 - 0.738, 1e-12);
  EXPECT_TRUE(f[1].X_WF.translation().head<2>().isApprox(Eigen::Vector2d(0.075, 0.1), 1e-12));
  EXPECT_EQ(inferSupports({box(0.1, 0.1, 0.74), box(0.05, 0.15, 0.77)}).size(), 1u);
}

TEST(SupportInference, LowLevelsAreBlocksAndTheFloorNeedsNothing) {
  const auto low = inferSupports({box(0, 0, 0.2)});
  ASSERT_EQ(low.size(), 1u);
  EXPECT_EQ(low[0].kind, FurnitureKind::Box);
  EXPECT_EQ(low[0].name, "block_1");
  EXPECT_TRUE(inferSupports({box(0, 0, 0.0)}).empty());
}

}  // namespace
}  // namespace asr
