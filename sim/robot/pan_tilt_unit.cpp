#include "sim/robot/pan_tilt_unit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asr::sim {

PanTiltDrive::PanTiltDrive(const PanTiltUnit& limits, const PanTilt& start) : limits_(limits) {
  if (!(limits.pan_min <= limits.pan_max) || !(limits.tilt_min <= limits.tilt_max))
    throw std::invalid_argument("PanTiltDrive: a minimum exceeds its maximum");
  if (!(limits.pan_speed > 0) || !(limits.tilt_speed > 0) || !std::isfinite(limits.pan_speed) ||
      !std::isfinite(limits.tilt_speed))
    throw std::invalid_argument("PanTiltDrive: speeds must be > 0");
  current_ = clamped(start);
}

PanTilt PanTiltDrive::clamped(const PanTilt& t) const {
  return PanTilt{std::clamp(t.pan, limits_.pan_min, limits_.pan_max),
                 std::clamp(t.tilt, limits_.tilt_min, limits_.tilt_max)};
}

double PanTiltDrive::durationTo(const PanTilt& target) const {
  const PanTilt t = clamped(target);
  return std::max(std::abs(t.pan - current_.pan) / limits_.pan_speed,
                  std::abs(t.tilt - current_.tilt) / limits_.tilt_speed);
}

double PanTiltDrive::moveTo(const PanTilt& target) {
  const double seconds = durationTo(target);
  current_ = clamped(target);
  return seconds;
}

}  // namespace asr::sim
