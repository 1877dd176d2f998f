#include "sim/robot/diff_drive_base.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry/angles.h"

namespace asr::sim {
namespace {

double positive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0)
    throw std::invalid_argument(std::string("DiffDriveBase: ") + name + " must be > 0");
  return v;
}

// Moves `current` towards `target` by at most `max_change`.
double approach(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

}  // namespace

DiffDriveBase::DiffDriveBase(const Robot& robot, const BaseState& start)
    : state_(start),
      max_v_(positive(robot.max_linear_speed, "max_linear_speed")),
      max_w_(positive(robot.max_angular_speed, "max_angular_speed")),
      accel_v_(positive(robot.max_linear_accel, "max_linear_accel")),
      accel_w_(positive(robot.max_angular_accel, "max_angular_accel")),
      half_wheel_base_(positive(robot.wheel_base, "wheel_base") / 2) {
  state_.heading = wrapToPi(state_.heading);
}

void DiffDriveBase::step(double v_cmd, double w_cmd, double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("DiffDriveBase: dt must be > 0");
  double w = std::clamp(w_cmd, -max_w_, max_w_);
  // Turning takes wheel speed first: the faster wheel would exceed the top speed otherwise.
  w = std::clamp(w, -max_v_ / half_wheel_base_, max_v_ / half_wheel_base_);
  const double v_room = max_v_ - std::abs(w) * half_wheel_base_;
  double v = std::clamp(v_cmd, -v_room, v_room);
  v = approach(state_.v, v, accel_v_ * dt);
  w = approach(state_.w, w, accel_w_ * dt);
  // The wheel limit holds in every step, also while the turn rate is still ramping.
  const double v_left = max_v_ - std::abs(w) * half_wheel_base_;
  v = std::clamp(v, -v_left, v_left);

  // Exact integration of a constant (v, w) over dt: a circular arc (a line for w = 0).
  const double th = state_.heading;
  const double dth = w * dt;
  if (std::abs(dth) < 1e-9) {
    state_.x += v * dt * std::cos(th + dth / 2);
    state_.y += v * dt * std::sin(th + dth / 2);
  } else {
    const double r = v / w;
    state_.x += r * (std::sin(th + dth) - std::sin(th));
    state_.y -= r * (std::cos(th + dth) - std::cos(th));
  }
  state_.heading = wrapToPi(th + dth);
  state_.v = v;
  state_.w = w;
}

}  // namespace asr::sim
