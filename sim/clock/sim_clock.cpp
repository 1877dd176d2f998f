#include "sim/clock/sim_clock.h"

#include <cmath>
#include <stdexcept>

namespace asr::sim {

void SimClock::advance(Activity activity, double seconds) {
  if (!std::isfinite(seconds) || seconds < 0)
    throw std::invalid_argument("SimClock::advance: duration must be finite and >= 0");
  now_ += seconds;
  totals_[static_cast<int>(activity)] += seconds;
}

}  // namespace asr::sim
