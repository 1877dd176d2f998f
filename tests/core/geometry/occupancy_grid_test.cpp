#include "core/geometry/occupancy_grid.h"

#include <gtest/gtest.h>

namespace asr {
namespace {

TEST(OccupancyGrid, WorldCellConversion) {
  OccupancyGrid g({1.0, 2.0}, 0.5, 4, 3, CellState::Free);
  EXPECT_EQ(g.size(), Eigen::Vector2d(2.0, 1.5));
  EXPECT_EQ(*g.cellOf({1.0, 2.0}), Eigen::Vector2i(0, 0));
  EXPECT_EQ(*g.cellOf({2.74, 3.49}), Eigen::Vector2i(3, 2));
  EXPECT_FALSE(g.cellOf({3.0, 2.5}));
  EXPECT_FALSE(g.cellOf({0.99, 2.5}));
  EXPECT_EQ(g.cellCenter(1, 2), Eigen::Vector2d(1.75, 3.25));
  EXPECT_EQ(g.stateAt({10, 10}), CellState::Unknown);
  g.setState(1, 2, CellState::Occupied);
  EXPECT_EQ(g.stateAt({1.75, 3.25}), CellState::Occupied);
  EXPECT_THROW(g.state(4, 0), std::out_of_range);
  EXPECT_THROW(OccupancyGrid({0, 0}, 0.0, 1, 1), std::invalid_argument);
}

TEST(OccupancyGrid, InflationByRadius) {
  OccupancyGrid g({0, 0}, 0.1, 11, 11, CellState::Free);
  g.setState(5, 5, CellState::Occupied);
  g.setState(0, 10, CellState::Unknown);
  const OccupancyGrid i = g.inflated(0.2);
  EXPECT_EQ(i.state(7, 5), CellState::Occupied);  // 0.2 away
  EXPECT_EQ(i.state(6, 6), CellState::Occupied);  // 0.141 away
  EXPECT_EQ(i.state(7, 6), CellState::Free);      // 0.224 away
  EXPECT_EQ(i.state(8, 5), CellState::Free);
  EXPECT_EQ(i.state(0, 10), CellState::Unknown);
  EXPECT_EQ(g.state(7, 5), CellState::Free);  // the original is unchanged
  EXPECT_EQ(g.inflated(0.0), g);
  EXPECT_THROW(g.inflated(-1), std::invalid_argument);
}

TEST(OccupancyGrid, FillBox) {
  OccupancyGrid g({0, 0}, 0.1, 10, 10, CellState::Free);
  g.fillBox({0.2, 0.2}, {0.4, 0.3}, CellState::Occupied);
  EXPECT_EQ(g.state(2, 2), CellState::Occupied);
  EXPECT_EQ(g.state(3, 2), CellState::Occupied);
  EXPECT_EQ(g.state(4, 2), CellState::Free);
  EXPECT_EQ(g.state(2, 3), CellState::Free);
}

}  // namespace
}  // namespace asr
