#include "core/world/furniture_geometry.h"

#include <gtest/gtest.h>

namespace asr {
namespace {

Furniture table() {
  Furniture f;
  f.name = "table";
  f.kind = FurnitureKind::Table;
  f.X_WF = makePlanarPose(2.0, 3.0, M_PI / 2);
  f.size = Eigen::Vector3d(1.2, 0.8, 0.75);
  return f;
}

TEST(FurnitureGeometry, TableHasTopAndFourLegsInsideItsFootprint) {
  const auto parts = furnitureParts(table());
  ASSERT_EQ(parts.size(), 5u);
  // The top's upper face is at the table height.
  const auto top = parts[0].box.worldBounds();
  EXPECT_NEAR(top.max().z(), 0.75, 1e-9);
  // Turned by 90 deg, the 1.2 m side runs along world y.
  EXPECT_NEAR(top.sizes().y(), 1.2, 1e-9);
  EXPECT_NEAR(top.sizes().x(), 0.8, 1e-9);
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const auto leg = parts[i].box.worldBounds();
    EXPECT_NEAR(leg.min().z(), 0.0, 1e-9);
    EXPECT_LE(leg.max().z(), top.min().z() + 1e-9);
    EXPECT_TRUE(top.min().x() <= leg.min().x() && leg.max().x() <= top.max().x());
    EXPECT_TRUE(top.min().y() <= leg.min().y() && leg.max().y() <= top.max().y());
  }
}

// A rack on a table (its frame at the table top): twelve bars of 1 cm inside its box, none
// below the surface it stands on; it offers no support surface (core/world/support_surfaces.h).
TEST(FurnitureGeometry, RackIsTwelveBarsInsideItsBox) {
  Furniture f;
  f.name = "rack";
  f.kind = FurnitureKind::Rack;
  f.X_WF = makePlanarPose(1.0, 2.0, 0.0, 0.75);
  f.size = Eigen::Vector3d(0.4, 0.3, 0.2);
  const auto parts = furnitureParts(f);
  ASSERT_EQ(parts.size(), 12u);
  const Eigen::AlignedBox3d outer(
      Eigen::Vector3d(0.8, 1.85, 0.75) - Eigen::Vector3d::Constant(1e-9),
      Eigen::Vector3d(1.2, 2.15, 0.95) + Eigen::Vector3d::Constant(1e-9));
  int vertical = 0;
  for (const auto& p : parts) {
    const auto b = p.box.worldBounds();
    EXPECT_TRUE(outer.contains(b)) << b.min().transpose() << " / " << b.max().transpose();
    EXPECT_NEAR(b.sizes().minCoeff(), 0.01, 1e-9);
    vertical += std::abs(b.sizes().z() - 0.2) < 1e-9;
  }
  EXPECT_EQ(vertical, 4);
}

TEST(FurnitureGeometry, ShelfBoardsTopsAreAtTheirLevels) {
  Furniture f;
  f.name = "shelf";
  f.kind = FurnitureKind::Shelf;
  f.size = Eigen::Vector3d(0.4, 1.0, 1.6);
  f.shelf_levels = {0.75, 1.25};
  const auto parts = furnitureParts(f);
  // two sides, a back, two boards and the top
  ASSERT_EQ(parts.size(), 6u);
  EXPECT_NEAR(parts[3].box.worldBounds().max().z(), 0.75, 1e-9);
  EXPECT_NEAR(parts[4].box.worldBounds().max().z(), 1.25, 1e-9);
  EXPECT_NEAR(parts[5].box.worldBounds().max().z(), 1.6, 1e-9);
  // The back is at -x, the opening at +x.
  EXPECT_LT(parts[2].box.X_WB.translation().x(), 0.0);
}

TEST(FurnitureGeometry, BoundaryWallsLeaveTheWholeFloorFree) {
  World w;
  w.room_size = Eigen::Vector3d(6, 4, 2.5);
  const auto walls = wallParts(w);
  ASSERT_EQ(walls.size(), 4u);
  const Eigen::AlignedBox3d floor(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4, 2.5));
  for (const auto& wall : walls) {
    const auto b = wall.box.worldBounds();
    const auto overlap = b.intersection(floor);
    EXPECT_TRUE(overlap.isEmpty() || overlap.volume() < 1e-9) << wall.owner;
    EXPECT_NEAR(b.max().z(), 2.5, 1e-9);
  }
}

TEST(FurnitureGeometry, ExtraWallRunsBetweenItsEndpoints) {
  World w;
  w.boundary_walls = false;
  w.walls.push_back({Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 3), 0.2, 2.0});
  const auto walls = wallParts(w);
  ASSERT_EQ(walls.size(), 1u);
  const auto b = walls[0].box.worldBounds();
  EXPECT_NEAR(b.min().y(), 1.0, 1e-9);
  EXPECT_NEAR(b.max().y(), 3.0, 1e-9);
  EXPECT_NEAR(b.sizes().x(), 0.2, 1e-9);
}

TEST(FurnitureGeometry, MeshFurnitureHasNoBoxParts) {
  Furniture f;
  f.kind = FurnitureKind::Mesh;
  EXPECT_TRUE(furnitureParts(f).empty());
}

}  // namespace
}  // namespace asr
