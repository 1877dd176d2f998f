#pragma once
// The simulated clock (docs/simulator.md, "Clock"): every robot action advances it by the time
// the action would take on the robot (driving from the integrated motion, PTU motion from its
// speeds, detection from the recogniser runtimes). Algorithm computation is wall time and is
// measured by the caller, not here.

#include <array>

namespace asr::sim {

enum class Activity { Driving, Ptu, Detection };

class SimClock {
 public:
  double now() const { return now_; }
  // Advances by `seconds` (>= 0, finite; else std::invalid_argument) spent on `activity`.
  void advance(Activity activity, double seconds);
  // Simulated seconds spent on one activity so far.
  double total(Activity activity) const { return totals_[static_cast<int>(activity)]; }

 private:
  double now_ = 0.0;
  std::array<double, 3> totals_{};
};

}  // namespace asr::sim
