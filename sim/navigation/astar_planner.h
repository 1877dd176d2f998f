#pragma once
// The global planner (docs/simulator.md, "Navigation"): A* over the 8-connected cells of the
// floor map, costed by clearance. A cell is safe when its centre is at least
// robot_radius + half a cell diagonal from every occupied cell centre, so the robot's disc at the
// centre cannot touch the obstacle that made that cell occupied. Safe cells closer than
// `clearance` beyond that cost up to (1 + penalty) times their length, so paths keep away from
// furniture where the room allows. Unsafe cells are entered only when leaving obstacles (each
// step not decreasing clearance, so a robot that stopped close to a wall can get away) or as the
// goal. The path is then shortened by straight shortcuts that never come closer to obstacles
// than the A* path did on the stretch they replace. Bounded: at most `max_expansions` cells.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/occupancy_grid.h"
#include "sim/navigation/clearance_map.h"

namespace asr::sim {

struct PlannerOptions {
  double robot_radius = 0.35;  // m
  double clearance = 0.10;     // m beyond the safe distance where cells cost extra
  double penalty = 4.0;        // extra cost factor right at the safe distance
  int max_expansions = 1000000;
};

enum class PlanStatus { Found, StartOutside, GoalBlocked, NoPath, ExpansionLimit };
const char* toString(PlanStatus status);

struct Plan {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<Eigen::Vector2d> waypoints_W;  // start first, goal last (exact positions)
  int expansions = 0;
  double length_m = 0;
};

class AStarPlanner {
 public:
  // Throws std::invalid_argument for a non-positive radius or expansion cap, or negative
  // clearance or penalty.
  AStarPlanner(const OccupancyGrid& grid, const PlannerOptions& options);

  // The goal is blocked when it is outside the map or its cell's clearance is below the robot
  // radius (the body would overlap the obstacle that occupies the neighbouring cell).
  Plan plan(const Eigen::Vector2d& start_W, const Eigen::Vector2d& goal_W) const;

  // Clearance (m) of the cell containing p_W; 0 outside the map.
  double clearanceAt(const Eigen::Vector2d& p_W) const;
  double safeDistance() const { return safe_; }
  const OccupancyGrid& grid() const { return grid_; }

 private:
  std::vector<Eigen::Vector2d> shortcut(const std::vector<int>& cells,
                                        const Eigen::Vector2d& start_W,
                                        const Eigen::Vector2d& goal_W) const;
  double segmentClearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  double stepCostFactor(int cell) const;

  OccupancyGrid grid_;
  ClearanceMap clearance_;
  PlannerOptions options_;
  double safe_;
};

}  // namespace asr::sim
