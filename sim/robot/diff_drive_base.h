#pragma once
// A differential-drive base (docs/simulator.md, "Robot model"): commanded forward speed v and
// turn rate w are limited by the scenario's speed limits, by the wheel speed limit
// (|v| + |w| * wheel_base / 2 <= max_linear_speed: neither wheel can exceed the top speed) and by
// the acceleration limits, then integrated exactly along a circular arc over one fixed time step.

#include "core/scenario/scenario.h"

namespace asr::sim {

struct BaseState {
  double x = 0.0, y = 0.0, heading = 0.0;  // m, m, rad (wrapped into (-pi, pi])
  double v = 0.0;                          // forward speed, m/s
  double w = 0.0;                          // turn rate, rad/s (positive turns left)
};

class DiffDriveBase {
 public:
  // Throws std::invalid_argument unless every limit of `robot` is positive and finite.
  DiffDriveBase(const Robot& robot, const BaseState& start);

  // Applies (v_cmd, w_cmd) for `dt` seconds (> 0) within the limits above.
  void step(double v_cmd, double w_cmd, double dt);

  const BaseState& state() const { return state_; }
  void setState(const BaseState& s) { state_ = s; }
  bool stopped() const { return state_.v == 0.0 && state_.w == 0.0; }

  double maxLinearSpeed() const { return max_v_; }
  double maxAngularSpeed() const { return max_w_; }
  double linearAccel() const { return accel_v_; }
  double angularAccel() const { return accel_w_; }

 private:
  BaseState state_;
  double max_v_, max_w_, accel_v_, accel_w_, half_wheel_base_;
};

}  // namespace asr::sim
