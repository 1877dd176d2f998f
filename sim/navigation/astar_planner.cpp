#include "sim/navigation/astar_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace asr::sim {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Found:
      return "found";
    case PlanStatus::StartOutside:
      return "start outside the map";
    case PlanStatus::GoalBlocked:
      return "goal blocked";
    case PlanStatus::NoPath:
      return "no path";
    case PlanStatus::ExpansionLimit:
      return "planner expansion limit reached";
  }
  return "?";
}

AStarPlanner::AStarPlanner(const OccupancyGrid& grid, const PlannerOptions& options)
    : grid_(grid), clearance_(grid), options_(options) {
  if (!(options.robot_radius > 0)) throw std::invalid_argument("planner: robot_radius must be > 0");
  if (!(options.clearance >= 0) || !(options.penalty >= 0))
    throw std::invalid_argument("planner: clearance and penalty must be >= 0");
  if (options.max_expansions <= 0)
    throw std::invalid_argument("planner: max_expansions must be > 0");
  safe_ = options.robot_radius + grid.resolution() * std::sqrt(0.5);
}

double AStarPlanner::clearanceAt(const Eigen::Vector2d& p_W) const {
  const auto c = grid_.cellOf(p_W);
  return c ? clearance_.at(c->x(), c->y()) : 0.0;
}

double AStarPlanner::stepCostFactor(int cell) const {
  const double d = clearance_.at(cell % grid_.width(), cell / grid_.width());
  if (options_.clearance <= 0 || d >= safe_ + options_.clearance) return 1.0;
  const double closeness = std::clamp(1.0 - (d - safe_) / options_.clearance, 0.0, 1.0);
  return 1.0 + options_.penalty * closeness;
}

Plan AStarPlanner::plan(const Eigen::Vector2d& start_W, const Eigen::Vector2d& goal_W) const {
  Plan out;
  const auto start = grid_.cellOf(start_W);
  const auto goal = grid_.cellOf(goal_W);
  if (!start) {
    out.status = PlanStatus::StartOutside;
    return out;
  }
  if (!goal || clearance_.at(goal->x(), goal->y()) < options_.robot_radius) {
    out.status = PlanStatus::GoalBlocked;
    return out;
  }
  const int w = grid_.width();
  const int s = start->y() * w + start->x(), g = goal->y() * w + goal->x();
  const std::size_t n = static_cast<std::size_t>(w) * grid_.height();
  const double res = grid_.resolution();
  auto heuristic = [&](int i) {  // octile distance: admissible, every factor is >= 1
    const double dx = std::abs(i % w - goal->x()), dy = std::abs(i / w - goal->y());
    return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy));
  };
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[s] = 0;
  open.push({heuristic(s), s});
  bool found = false;
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    if (i == g) {
      found = true;
      break;
    }
    if (++out.expansions >= options_.max_expansions) {
      out.status = PlanStatus::ExpansionLimit;
      return out;
    }
    const int ix = i % w, iy = i / w;
    const double here = clearance_.at(ix, iy);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = ix + dx, ny = iy + dy;
        if ((dx == 0 && dy == 0) || !grid_.inBounds(nx, ny)) continue;
        const int j = ny * w + nx;
        if (closed[j]) continue;
        const double there = clearance_.at(nx, ny);
        if (there < safe_ && there < here && j != g) continue;
        if (there < safe_ && j == g && there < options_.robot_radius) continue;
        const double step = res * ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        const double c = cost[i] + step * stepCostFactor(j);
        if (c < cost[j]) {
          cost[j] = c;
          parent[j] = i;
          open.push({c + heuristic(j), j});
        }
      }
  }
  if (!found) {
    out.status = PlanStatus::NoPath;
    return out;
  }
  std::vector<int> cells;
  for (int i = g; i != -1; i = parent[i]) cells.push_back(i);
  std::reverse(cells.begin(), cells.end());
  out.waypoints_W = shortcut(cells, start_W, goal_W);
  for (std::size_t k = 1; k < out.waypoints_W.size(); ++k)
    out.length_m += (out.waypoints_W[k] - out.waypoints_W[k - 1]).norm();
  out.status = PlanStatus::Found;
  return out;
}

double AStarPlanner::segmentClearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double step = grid_.resolution() / 4;
  const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= samples; ++k)
    lowest = std::min(lowest, clearanceAt(a + (b - a) * (double(k) / samples)));
  return lowest;
}

std::vector<Eigen::Vector2d> AStarPlanner::shortcut(const std::vector<int>& cells,
                                                    const Eigen::Vector2d& start_W,
                                                    const Eigen::Vector2d& goal_W) const {
  const int w = grid_.width();
  std::vector<Eigen::Vector2d> points;
  points.reserve(cells.size());
  for (const int c : cells) points.push_back(grid_.cellCenter(c % w, c / w));
  points.front() = start_W;
  if (cells.size() == 1)
    points.push_back(goal_W);
  else
    points.back() = goal_W;
  const double comfortable = safe_ + options_.clearance;

  // The legs from an unsafe start to the first safe cell and from the last safe cell to an
  // unsafe goal stay cell by cell: there A* moved straight away from (or towards) the obstacle,
  // which a shortcut would skim instead.
  std::size_t first = 0, last = points.size() - 1;
  while (first < last && clearanceAt(points[first]) < safe_) ++first;
  while (last > first && clearanceAt(points[last]) < safe_) --last;

  std::vector<Eigen::Vector2d> out(points.begin(), points.begin() + first + 1);
  std::size_t i = first;
  while (i < last) {
    std::size_t best = i + 1;
    double stretch = std::min(clearanceAt(points[i]), clearanceAt(points[i + 1]));
    for (std::size_t j = i + 2; j <= last; ++j) {
      stretch = std::min(stretch, clearanceAt(points[j]));
      if (segmentClearance(points[i], points[j]) + 1e-9 < std::min(stretch, comfortable)) break;
      best = j;
    }
    out.push_back(points[best]);
    i = best;
  }
  out.insert(out.end(), points.begin() + last + 1, points.end());
  return out;
}

}  // namespace asr::sim
