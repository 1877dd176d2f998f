#include "sim/navigation/laser_scan.h"

#include <gtest/gtest.h>

#include "tests/sim/robot/sim_test_world.h"

namespace asr::sim {
namespace {

TEST(LaserScan, MeasuresTheDistancesToTheWalls) {
  MeshLibrary meshes;
  const CollisionWorld world(testing::tableRoom(), testing::southOfTable(), meshes);
  LaserParams p;
  p.beams = 5;
  p.fov_rad = M_PI;  // right, half right, ahead, half left, left
  p.height_m = 0.3;
  const LaserScan scan = simulateLaserScan(world, 1.0, 1.0, 0.0, p);
  ASSERT_EQ(scan.ranges_m.size(), 5u);
  EXPECT_NEAR(scan.angles_rad[0], -M_PI / 2, 1e-12);
  EXPECT_NEAR(scan.ranges_m[0], 1.0, 1e-3);  // the south wall's inner face at y = 0
  EXPECT_NEAR(scan.ranges_m[2], 5.0, 1e-3);  // the east wall at x = 6, under the table's y
  EXPECT_NEAR(scan.ranges_m[4], 3.0, 1e-3);  // the north wall at y = 4
  EXPECT_EQ(scan.hits_W.size(), 5u);
  p.max_range_m = 2.0;
  const LaserScan short_range = simulateLaserScan(world, 1.0, 1.0, 0.0, p);
  EXPECT_DOUBLE_EQ(short_range.ranges_m[2], 2.0);
  EXPECT_EQ(short_range.hits_W.size(), 2u);  // only the two nearer walls
}

}  // namespace
}  // namespace asr::sim
