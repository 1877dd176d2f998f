#pragma once
// The pan-tilt unit (docs/simulator.md, "Robot model"): pan and tilt are clamped to the
// scenario's limits; both axes turn at once at their constant speeds, so a move takes as long
// as the slower axis needs.

#include "core/scenario/scenario.h"

namespace asr::sim {

struct PanTilt {
  double pan = 0.0, tilt = 0.0;  // rad
};

class PanTiltDrive {
 public:
  // Throws std::invalid_argument for min > max or a speed that is not positive.
  PanTiltDrive(const PanTiltUnit& limits, const PanTilt& start);

  const PanTilt& current() const { return current_; }
  // The target clamped to the limits.
  PanTilt clamped(const PanTilt& target) const;
  // Seconds the move from the current angles to clamped(target) takes.
  double durationTo(const PanTilt& target) const;
  // Moves to clamped(target); returns the seconds it took.
  double moveTo(const PanTilt& target);

 private:
  PanTiltUnit limits_;
  PanTilt current_;
};

}  // namespace asr::sim
