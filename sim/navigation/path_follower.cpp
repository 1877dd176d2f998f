#include "sim/navigation/path_follower.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry/angles.h"

namespace asr::sim {
namespace {

constexpr double kGentleTurn = 15.0 * M_PI / 180;  // corners below this are driven through
constexpr double kGentleSwitch = 0.05;             // m before a gentle corner: the next segment
constexpr double kAligned = 2.0 * M_PI / 180;      // a turn in place ends within this error
constexpr double kSteerGain = 3.0;                 // 1/s: turn rate per radian of heading error
constexpr int kMaxReapproaches = 3;

double bearingOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

// A turn rate towards a heading error that still lets the base stop at it.
double turnRate(double err, const DiffDriveBase& base) {
  const double stoppable = std::sqrt(2 * base.angularAccel() * std::abs(err));
  return std::copysign(
      std::min({base.maxAngularSpeed(), 0.9 * stoppable, kSteerGain * std::abs(err)}), err);
}

}  // namespace

PathFollower::PathFollower(const FollowerOptions& options) : options_(options) {
  if (!(options.time_step_s > 0)) throw std::invalid_argument("follower: time step must be > 0");
  if (!(options.goal_tolerance_m > 0) || !(options.goal_tolerance_rad > 0))
    throw std::invalid_argument("follower: goal tolerances must be > 0");
}

FollowResult PathFollower::follow(DiffDriveBase& base, const std::vector<Eigen::Vector2d>& path,
                                  double goal_heading, const BodyCheck& collides,
                                  std::vector<Eigen::Vector2d>& trace) const {
  if (path.empty()) throw std::invalid_argument("follower: empty path");
  const double dt = options_.time_step_s;
  const long max_steps = static_cast<long>(std::ceil(options_.max_time_s / dt));
  FollowResult result;
  std::size_t k = std::min<std::size_t>(1, path.size() - 1);
  Eigen::Vector2d seg_start(base.state().x, base.state().y);
  Eigen::Vector2d recorded = seg_start;
  bool turning = false;   // at the goal, turning to its heading
  bool aligning = false;  // stopped to turn in place towards the path
  int reapproaches = 0;

  for (long step = 0;; ++step) {
    const BaseState s = base.state();
    const Eigen::Vector2d p(s.x, s.y);
    double v_cmd = 0, w_cmd = 0;
    if (!turning) {
      Eigen::Vector2d u, target;
      double along = 0;
      bool final = false;
      for (;;) {
        target = path[k];
        const Eigen::Vector2d dir = target - seg_start;
        u = dir.norm() > 1e-9 ? Eigen::Vector2d(dir.normalized())
                              : Eigen::Vector2d(std::cos(s.heading), std::sin(s.heading));
        along = (target - p).dot(u);
        final = k + 1 == path.size();
        if (final) break;
        const Eigen::Vector2d next = path[k + 1] - target;
        const double turn = std::abs(angleDifference(bearingOf(next), bearingOf(u)));
        const bool gentle = turn < kGentleTurn;
        const bool passed = gentle ? along <= kGentleSwitch
                                   : (along <= 0.02 && std::abs(s.v) < 0.05) || along <= -0.05;
        if (!passed) break;
        seg_start = target;
        ++k;
      }
      const double d = (target - p).norm();
      double stop_distance = along;
      if (!final) {
        const Eigen::Vector2d next = path[k + 1] - target;
        if (std::abs(angleDifference(bearingOf(next), bearingOf(u))) < kGentleTurn)
          stop_distance += next.norm();
      }
      const bool at_goal_line = final && (along <= 0.002 || d <= options_.goal_tolerance_m / 2);
      if (at_goal_line && base.stopped()) {
        if (d <= options_.goal_tolerance_m) {
          turning = true;
        } else if (++reapproaches > kMaxReapproaches) {
          result.status = FollowStatus::Missed;
          break;
        } else {
          seg_start = p;  // approach the goal again, straight from here
        }
        continue;
      }
      const Eigen::Vector2d carrot = target - u * std::max(0.0, along - options_.lookahead_m);
      const double bearing = along > 0.05 ? bearingOf(carrot - p) : bearingOf(u);
      const double err = angleDifference(bearing, s.heading);
      // Hysteresis: a large error stops the base until it has turned almost onto the path, so
      // it never drives off sideways while still turning.
      if (std::abs(err) > options_.turn_in_place_rad) aligning = true;
      if (std::abs(err) <= kAligned) aligning = false;
      if (!at_goal_line) w_cmd = turnRate(err, base);  // at the goal line: brake to a stop
      if (!at_goal_line && !aligning)
        v_cmd = std::sqrt(2 * base.linearAccel() * std::max(0.0, stop_distance)) * std::cos(err);
    }
    if (turning) {
      const double err = angleDifference(goal_heading, s.heading);
      if (std::abs(err) <= options_.goal_tolerance_rad && base.stopped()) break;
      if (std::abs(err) > options_.goal_tolerance_rad / 2) w_cmd = turnRate(err, base);
    }
    if (step >= max_steps) {
      result.status = FollowStatus::TimedOut;
      break;
    }
    base.step(v_cmd, w_cmd, dt);
    result.duration_s += dt;
    const BaseState moved = base.state();
    const Eigen::Vector2d q(moved.x, moved.y);
    if (q != p && collides(q.x(), q.y())) {
      BaseState back = s;
      back.v = back.w = 0;
      base.setState(back);
      // Touching something on the last metres within the goal tolerance is arriving.
      if (!turning && (path.back() - p).norm() <= options_.goal_tolerance_m) {
        turning = true;
        continue;
      }
      result.status = FollowStatus::Blocked;
      break;
    }
    result.distance_m += (q - p).norm();
    if ((q - recorded).norm() >= options_.record_spacing_m) {
      trace.push_back(q);
      recorded = q;
    }
  }
  const Eigen::Vector2d end(base.state().x, base.state().y);
  if (end != recorded) trace.push_back(end);
  return result;
}

}  // namespace asr::sim
