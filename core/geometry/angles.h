#pragma once
// Angle arithmetic in radians. Degrees exist only at the YAML edge (docs/conventions.md), which
// is what degToRad/radToDeg are for.

#include <numbers>

namespace asr {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// `a` wrapped into (-pi, pi]: pi and -pi both give pi. NaN stays NaN; +-inf gives NaN.
double wrapToPi(double a);

// `a` wrapped into [0, 2pi): 2pi gives 0. NaN stays NaN; +-inf gives NaN.
double wrapToTwoPi(double a);

// The shortest signed rotation from b to a, i.e. a - b wrapped into (-pi, pi].
double angleDifference(double a, double b);

constexpr double degToRad(double deg) { return deg * (kPi / 180.0); }
constexpr double radToDeg(double rad) { return rad * (180.0 / kPi); }

}  // namespace asr
