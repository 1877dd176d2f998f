#include "sim/navigation/clearance_map.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asr::sim {
namespace {

TEST(ClearanceMap, IsTheDistanceToTheNearestOccupiedCellCentre) {
  OccupancyGrid grid(Eigen::Vector2d::Zero(), 0.1, 30, 20, CellState::Free);
  grid.setState(5, 5, CellState::Occupied);
  grid.setState(25, 15, CellState::Occupied);
  const ClearanceMap map(grid);
  EXPECT_EQ(map.at(5, 5), 0.0);
  EXPECT_NEAR(map.at(8, 9), 0.5, 1e-12);  // (3, 4) cells away
  EXPECT_NEAR(map.at(20, 15), 0.5, 1e-12);
  EXPECT_NEAR(map.at(0, 19), 0.1 * std::hypot(5, 14), 1e-12);
  // Brute force over every cell.
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 30; ++x) {
      const double expected = 0.1 * std::min(std::hypot(x - 5, y - 5), std::hypot(x - 25, y - 15));
      EXPECT_NEAR(map.at(x, y), expected, 1e-9) << x << ", " << y;
    }
}

TEST(ClearanceMap, UnknownCountsAsOccupiedAndAnEmptyMapIsInfinitelyClear) {
  OccupancyGrid grid(Eigen::Vector2d::Zero(), 0.1, 10, 10, CellState::Free);
  EXPECT_TRUE(std::isinf(ClearanceMap(grid).at(3, 3)));
  grid.setState(0, 0, CellState::Unknown);
  EXPECT_NEAR(ClearanceMap(grid).at(3, 4), 0.5, 1e-12);
  EXPECT_THROW(ClearanceMap(grid).at(10, 0), std::out_of_range);
}

}  // namespace
}  // namespace asr::sim
