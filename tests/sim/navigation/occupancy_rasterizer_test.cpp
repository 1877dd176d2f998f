#include "sim/navigation/occupancy_rasterizer.h"

#include <gtest/gtest.h>

#include "tests/sim/robot/sim_test_world.h"

namespace asr::sim {
namespace {

TEST(OccupancyRasterizer, MarksFurnitureWallsAndTheRingOutsideTheRoom) {
  MeshLibrary meshes;
  const Scenario s = testing::tableRoom();  // table x 2..4, y 1.6..2.4; walls on the boundary
  const CollisionWorld world(s, testing::southOfTable(), meshes);
  const OccupancyGrid grid =
      rasterizeFloor(world, Eigen::Vector2d(6, 4), 0.05, FloorBand{0.02, 1.4});
  EXPECT_EQ(grid.width(), 122);
  EXPECT_EQ(grid.height(), 82);
  EXPECT_DOUBLE_EQ(grid.origin().x(), -0.05);
  auto at = [&](double x, double y) { return grid.stateAt(Eigen::Vector2d(x, y)); };
  EXPECT_EQ(at(3.0, 2.0), CellState::Occupied);    // under the table top
  EXPECT_EQ(at(2.02, 1.62), CellState::Occupied);  // the table's corner
  EXPECT_EQ(at(1.9, 2.0), CellState::Free);
  EXPECT_EQ(at(3.0, 1.0), CellState::Free);
  EXPECT_EQ(at(0.02, 2.0), CellState::Free);       // the room ends at the wall's inner face
  EXPECT_EQ(at(-0.02, 2.0), CellState::Occupied);  // in the wall, outside the room
  EXPECT_EQ(at(0.3, 2.0), CellState::Free);
}

TEST(OccupancyRasterizer, OnlyTheHeightBandCounts) {
  MeshLibrary meshes;
  Scenario s = testing::tableRoom();
  s.world.boundary_walls = false;
  const CollisionWorld world(s, testing::southOfTable(), meshes);
  // Above the table top (0.75 m) only the object on it (up to 0.95 m) remains.
  const OccupancyGrid high =
      rasterizeFloor(world, Eigen::Vector2d(6, 4), 0.05, FloorBand{0.8, 1.4});
  EXPECT_EQ(high.stateAt({2.5, 2.0}), CellState::Free);
  EXPECT_EQ(high.stateAt({3.0, 1.8}), CellState::Occupied);
  EXPECT_EQ(high.stateAt({-0.02, 2.0}), CellState::Occupied);  // the ring, even without walls
}

TEST(OccupancyRasterizer, RejectsABadBand) {
  MeshLibrary meshes;
  const CollisionWorld world(testing::tableRoom(), testing::southOfTable(), meshes);
  EXPECT_THROW(rasterizeFloor(world, {6, 4}, 0.05, FloorBand{1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(rasterizeFloor(world, {6, 4}, 0.0, FloorBand{}), std::invalid_argument);
}

TEST(OccupancyRasterizer, PatchFloorTestsTheFreeCellsOfTheChangedBoxesOnly) {
  MeshLibrary meshes;
  const Scenario s = testing::tableRoom();
  const CollisionWorld statics(s, Constellation{}, meshes);
  Constellation c = testing::southOfTable();
  c.objects.push_back({"box", "2", makePlanarPose(1.0, 1.0, 0.3)});  // on the floor
  const CollisionWorld world(s, c, meshes);
  const FloorBand band{0.02, 1.4};
  const OccupancyGrid base = rasterizeFloor(statics, {6, 4}, 0.05, band);
  const OccupancyGrid full = rasterizeFloor(world, {6, 4}, 0.05, band);
  ASSERT_FALSE(base == full);
  const std::vector<Eigen::AlignedBox3d> reach{world.objectReach(0), world.objectReach(1)};
  EXPECT_TRUE(patchFloor(base, world, {6, 4}, 0.05, band, reach) == full);
  // Nothing changed, or only above the band: nothing is tested again.
  EXPECT_TRUE(patchFloor(base, world, {6, 4}, 0.05, band, {}) == base);
  const Eigen::AlignedBox3d high(Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(6, 4, 2));
  EXPECT_TRUE(patchFloor(base, world, {6, 4}, 0.05, band, {high}) == base);
  // Only the box on the table, whose top covers every cell of the box: the map stays the same.
  EXPECT_TRUE(patchFloor(base, world, {6, 4}, 0.05, band, {reach[0]}) == base);
  EXPECT_EQ(base.stateAt({1.0, 1.0}), CellState::Free);
  EXPECT_EQ(full.stateAt({1.0, 1.0}), CellState::Occupied);
  EXPECT_THROW(patchFloor(base, world, {6, 3}, 0.05, band, {}), std::invalid_argument);
  EXPECT_THROW(patchFloor(base, world, {6, 4}, 0.04, band, {}), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
