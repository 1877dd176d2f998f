#include "sim/navigation/astar_planner.h"

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

// A 5 m x 3 m map (0.05 m cells) with a wall across x = 2.5 from y = 0 up to y = 2.
OccupancyGrid wallMap() {
  OccupancyGrid grid(Eigen::Vector2d::Zero(), 0.05, 100, 60, CellState::Free);
  grid.fillBox({2.45, 0.0}, {2.55, 2.0}, CellState::Occupied);
  return grid;
}

PlannerOptions options() {
  PlannerOptions o;
  o.robot_radius = 0.3;
  o.clearance = 0.1;
  return o;
}

TEST(AStarPlanner, GoesAroundTheWallKeepingItsDistance) {
  const AStarPlanner planner(wallMap(), options());
  const Plan plan = planner.plan({1.0, 1.0}, {4.0, 1.0});
  ASSERT_EQ(plan.status, PlanStatus::Found);
  EXPECT_EQ(plan.waypoints_W.front(), Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(plan.waypoints_W.back(), Eigen::Vector2d(4.0, 1.0));
  EXPECT_GT(plan.length_m, 2 * std::hypot(1.5, 1.0 + 0.3));  // over the wall's end at y = 2
  EXPECT_LT(plan.length_m, 5.0);
  EXPECT_LE(plan.waypoints_W.size(), 8u);  // shortcuts leave a few corners
  for (std::size_t k = 1; k < plan.waypoints_W.size(); ++k) {
    const Eigen::Vector2d a = plan.waypoints_W[k - 1], b = plan.waypoints_W[k];
    for (int i = 0; i <= 100; ++i)
      EXPECT_GE(planner.clearanceAt(a + (b - a) * (i / 100.0)), planner.safeDistance() - 1e-9);
  }
}

TEST(AStarPlanner, AGoalInsideOrNextToAnObstacleIsBlocked) {
  const AStarPlanner planner(wallMap(), options());
  EXPECT_EQ(planner.plan({1.0, 1.0}, {2.5, 1.0}).status, PlanStatus::GoalBlocked);
  EXPECT_EQ(planner.plan({1.0, 1.0}, {2.3, 1.0}).status, PlanStatus::GoalBlocked);
  EXPECT_EQ(planner.plan({1.0, 1.0}, {7.0, 1.0}).status, PlanStatus::GoalBlocked);  // off the map
  EXPECT_EQ(planner.plan({-1.0, 1.0}, {1.0, 1.0}).status, PlanStatus::StartOutside);
}

TEST(AStarPlanner, AnEnclosedGoalHasNoPath) {
  OccupancyGrid grid = wallMap();
  grid.fillBox({2.45, 0.0}, {2.55, 3.0}, CellState::Occupied);  // the wall now closes the map
  const AStarPlanner planner(grid, options());
  const Plan plan = planner.plan({1.0, 1.0}, {4.0, 1.0});
  EXPECT_EQ(plan.status, PlanStatus::NoPath);
  EXPECT_GT(plan.expansions, 100);
}

TEST(AStarPlanner, GivesUpAfterItsExpansionCap) {
  PlannerOptions o = options();
  o.max_expansions = 50;
  const Plan plan = AStarPlanner(wallMap(), o).plan({1.0, 1.0}, {4.0, 1.0});
  EXPECT_EQ(plan.status, PlanStatus::ExpansionLimit);
  EXPECT_EQ(plan.expansions, 50);
}

TEST(AStarPlanner, LeavesAStartCloseToAnObstacle) {
  const AStarPlanner planner(wallMap(), options());
  ASSERT_LT(planner.clearanceAt({2.2, 1.0}), planner.safeDistance());
  const Plan plan = planner.plan({2.2, 1.0}, {1.0, 1.0});
  ASSERT_EQ(plan.status, PlanStatus::Found);
  // Straight away from the wall: the leg inside the safe distance runs cell by cell, so the
  // length may exceed the straight 1.2 m by the step onto the cell centres (< one 0.05 m cell).
  EXPECT_GE(plan.length_m, 1.2 - 1e-9);
  EXPECT_LT(plan.length_m, 1.2 + 0.05);
}

TEST(AStarPlanner, PrefersClearanceOverTheShortestWay) {
  // A gap of 0.8 m (just wide enough for r = 0.3) beside the wall's end versus a wide detour.
  OccupancyGrid grid(Eigen::Vector2d::Zero(), 0.05, 100, 100, CellState::Free);
  grid.fillBox({2.45, 0.0}, {2.55, 2.0}, CellState::Occupied);
  grid.fillBox({2.45, 2.8}, {2.55, 5.0}, CellState::Occupied);
  PlannerOptions o = options();
  const Plan narrow = AStarPlanner(grid, o).plan({1.0, 2.4}, {4.0, 2.4});
  ASSERT_EQ(narrow.status, PlanStatus::Found);  // the only way is the gap
  EXPECT_NEAR(narrow.length_m, 3.0, 1e-9);
}

}  // namespace
}  // namespace asr::sim
