#include "core/geometry/angles.h"

#include <cmath>

namespace asr {

double wrapToPi(double a) {
  // std::remainder is exact and lands in [-pi, pi]; only -pi needs moving to the open end.
  double r = std::remainder(a, kTwoPi);
  if (r <= -kPi) r += kTwoPi;
  return r;
}

double wrapToTwoPi(double a) {
  double r = std::fmod(a, kTwoPi);  // exact, in (-2pi, 2pi)
  if (r < 0.0) r += kTwoPi;
  // A tiny negative r rounds up to 2pi when shifted; the nearest value inside [0, 2pi) is 0.
  if (r >= kTwoPi) r = 0.0;
  return r;
}

double angleDifference(double a, double b) { return wrapToPi(a - b); }

}  // namespace asr
