#include "core/strategies/aimed_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/robot/inverse_kinematics.h"

namespace asr {
namespace {

const std::vector<double>& kViewDistances = kViewRings;  // m, base to point, nearest first
constexpr int kBearings = 24;                            // base positions tried on a ring

// The configuration looking at p from base position `base` (r from p horizontally), if the base
// cell is free and the PTU can aim there.
std::optional<RobotConfiguration> aimFrom(const Eigen::Vector3d& p, const Eigen::Vector2d& base,
                                          double r, const OccupancyGrid& free, const Robot& robot) {
  if (free.stateAt(base) != CellState::Free) return std::nullopt;
  const double azimuth = std::atan2(p.y() - base.y(), p.x() - base.x());
  const double tilt = std::atan2(p.z() - pivotHeight(robot.mount, 0.0), r);
  const Pose3 X_WP = reachablePivotPose(robot.mount, base.x(), base.y(), azimuth, tilt);
  const auto c = configurationForView(robot.mount, robot.ptu, X_WP, azimuth);
  if (!c || free.stateAt({c->x, c->y}) != CellState::Free) return std::nullopt;
  return c;
}

}  // namespace

std::vector<RobotConfiguration> viewsAlong(const Eigen::Vector3d& p,
                                           const std::vector<Eigen::Vector3d>& directions_W,
                                           const RobotConfiguration& from,
                                           const OccupancyGrid& free, const Robot& robot) {
  std::vector<std::pair<double, RobotConfiguration>> views;
  for (const Eigen::Vector3d& d : directions_W) {
    const Eigen::Vector2d flat = d.head<2>();
    if (flat.norm() < 1e-6) continue;  // a line straight up or down: any bearing will do
    for (const double r : kViewDistances)
      if (const auto c = aimFrom(p, p.head<2>() + r * flat.normalized(), r, free, robot)) {
        views.emplace_back(std::hypot(c->x - from.x, c->y - from.y), *c);
        break;  // the nearest ring along this line
      }
  }
  std::stable_sort(views.begin(), views.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<RobotConfiguration> out;
  for (const auto& [d, c] : views) out.push_back(c);
  return out;
}

std::vector<RobotConfiguration> viewsAround(const Eigen::Vector3d& p, const OccupancyGrid& free,
                                            const Robot& robot, const std::vector<double>& rings) {
  std::vector<RobotConfiguration> out;
  for (const double r : rings)
    for (int k = 0; k < kBearings; ++k) {
      const double bearing = 2 * M_PI * k / kBearings;
      const Eigen::Vector2d base(p.x() + r * std::cos(bearing), p.y() + r * std::sin(bearing));
      if (const auto c = aimFrom(p, base, r, free, robot)) out.push_back(*c);
    }
  return out;
}

std::optional<RobotConfiguration> viewAt(const Eigen::Vector3d& p, const RobotConfiguration& from,
                                         const OccupancyGrid& free, const Robot& robot) {
  for (const double r : kViewDistances) {
    std::optional<RobotConfiguration> best;
    double best_d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kBearings; ++k) {
      const double bearing = 2 * M_PI * k / kBearings;
      const Eigen::Vector2d base(p.x() + r * std::cos(bearing), p.y() + r * std::sin(bearing));
      const auto c = aimFrom(p, base, r, free, robot);
      if (!c) continue;
      const double d = std::hypot(c->x - from.x, c->y - from.y);
      if (d < best_d) best_d = d, best = *c;
    }
    if (best) return best;  // the nearest ring with a free position
  }
  return std::nullopt;
}

}  // namespace asr
