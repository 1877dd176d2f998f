#include "core/world/support_surfaces.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"

namespace asr {
namespace {

Furniture furniture(const std::string& name, FurnitureKind kind, double yaw_deg = 0) {
  Furniture f;
  f.name = name;
  f.kind = kind;
  f.X_WF = makePlanarPose(3.0, 2.0, degToRad(yaw_deg));
  f.size = {2.0, 0.8, 0.75};
  return f;
}

TEST(SupportSurfaces, TablesAndBoxesByTheirTopShelvesByEveryBoardAndTopMeshesAndRacksNot) {
  World w;
  w.furniture.push_back(furniture("table", FurnitureKind::Table));
  Furniture shelf = furniture("shelf", FurnitureKind::Shelf);
  shelf.size = {0.4, 1.0, 1.6};
  shelf.shelf_levels = {0.8, 0.4};
  w.furniture.push_back(shelf);
  w.furniture.push_back(furniture("sideboard", FurnitureKind::Mesh));
  w.furniture.push_back(furniture("crate", FurnitureKind::Box));
  w.furniture.push_back(furniture("dish rack", FurnitureKind::Rack));

  const auto s = supportSurfaces(w);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].furniture, "table");
  EXPECT_NEAR(s[0].X_WS.translation().z(), 0.75, 1e-12);
  EXPECT_TRUE(s[0].size.isApprox(Eigen::Vector2d(2.0, 0.8)));
  const double shelf_heights[] = {0.4, 0.8, 1.6};  // boards bottom up, then the top
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s[1 + i].furniture, "shelf");
    EXPECT_NEAR(s[1 + i].X_WS.translation().z(), shelf_heights[i], 1e-12);
  }
  EXPECT_EQ(s[4].furniture, "crate");
}

TEST(SurfaceSamples, CellCentresOverTheTurnedSurfaceAtTheGivenHeight) {
  World w;
  w.furniture.push_back(furniture("table", FurnitureKind::Table, 90));
  const SupportSurface s = supportSurfaces(w).front();
  const auto pts = surfaceSamples(s, 0.25, 0.05);
  ASSERT_EQ(pts.size(), 8u * 4u);  // 2.0 / 0.25 x 0.8 / 0.25 (ceil)
  for (const auto& p : pts) {
    EXPECT_NEAR(p.z(), 0.8, 1e-12);
    // Turned by 90 deg: the 2 m side runs along world y.
    EXPECT_LE(std::abs(p.x() - 3.0), 0.4);
    EXPECT_LE(std::abs(p.y() - 2.0), 1.0);
  }
  EXPECT_NEAR(pts.front().y(), 2.0 - 1.0 + 0.125, 1e-12);  // half a cell in from the edge
  EXPECT_EQ(surfaceSamples(s, 5.0, 0.0).size(), 1u);       // at least one cell: the centre
  EXPECT_TRUE(surfaceSamples(s, 5.0, 0.0).front().isApprox(Eigen::Vector3d(3, 2, 0.75)));
  EXPECT_THROW(surfaceSamples(s, 0.0, 0.05), std::invalid_argument);
  EXPECT_THROW(surfaceSamples(s, 0.25, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace asr
