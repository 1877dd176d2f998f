#pragma once
// The rating shape of the paper's Sec. VI-C (footnote 6) in the form the original system uses
// (reference section 1.7): f(x, max) = 1/2 + 1/2 cos(pi x / max) for 0 <= x < max, else 0.
// Monotonically decreasing, f(0, max) = 1 and f(max, max) = 0.

#include <cmath>

#include "core/geometry/angles.h"

namespace asr::nbv {

inline double raisedCosine(double x, double max) {
  if (!(x < max)) return 0.0;
  return 0.5 + 0.5 * std::cos(kPi * x / max);
}

// The angle in [0, pi] whose cosine is `c` (clamped, so rounding never yields NaN).
inline double clampedAcos(double c) { return std::acos(c < -1.0 ? -1.0 : (c > 1.0 ? 1.0 : c)); }

}  // namespace asr::nbv
