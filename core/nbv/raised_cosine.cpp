#include "core/nbv/raised_cosine.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace asr::nbv {
namespace {

using Real = long double;
constexpr Real kPiL = 3.141592653589793238462643383279502884L;

}  // namespace

RaisedCosineShape::RaisedCosineShape(double max) : max_(max) {
  if (!(max > 0.0 && std::isfinite(max)))
    throw std::invalid_argument("raised cosine: max " + std::to_string(max) +
                                " must be finite and > 0");
  const Real m = max;
  fit_ = FittedPolynomial::fit(
      [m](Real x2) {
        const Real x = std::sqrt(std::max(x2, Real(0)));
        return x < m ? 0.5L + 0.5L * std::cos(kPiL * x / m) : Real(0);
      },
      0.0, max * max, kShapeTolerance);
}

RaisedCosineOfCosine::RaisedCosineOfCosine(double max) : max_(max), cos_max_(std::cos(max)) {
  if (!(max > 0.0 && max <= kPi))
    throw std::invalid_argument("raised cosine: max " + std::to_string(max) +
                                " rad outside (0, pi]");
  const Real m = max;
  const auto reference = [m](Real c) {
    const Real angle = std::acos(std::clamp(c, Real(-1), Real(1)));
    return angle < m ? 0.5L + 0.5L * std::cos(kPiL * angle / m) : Real(0);
  };
  fit_ = FittedPolynomial::fit(reference, cos_max_, 1.0, kShapeTolerance);
  if (fit_ && std::abs(kPi / max - 4.0) < 1e-12) {
    constexpr int kCheckPoints = 1024;  // as dense as the fit's own check
    bool close = true;
    for (int i = 0; i <= kCheckPoints && close; ++i) {
      const double c = cos_max_ + (1.0 - cos_max_) * i / kCheckPoints;
      if (!(c > cos_max_)) continue;
      const double w = 2 * c * c - 1;
      close = std::abs(Real(w * w) - reference(c)) <= kShapeTolerance;
    }
    double_angle_square_ = close;
  }
}

}  // namespace asr::nbv
