#pragma once
// The rating shape of the paper's Sec. VI-C (footnote 6) in the form the original system uses
// (docs/original-system.md, NBV utility): f(x, max) = 1/2 + 1/2 cos(pi x / max) for 0 <= x < max,
// else 0. Monotonically decreasing, f(0, max) = 1 and f(max, max) = 0.

#include <cmath>
#include <optional>

#include "core/geometry/angles.h"
#include "core/nbv/fitted_polynomial.h"

namespace asr::nbv {

inline double raisedCosine(double x, double max) {
  if (!(x < max)) return 0.0;
  return 0.5 + 0.5 * std::cos(kPi * x / max);
}

// The angle in [0, pi] whose cosine is `c` (clamped, so rounding never yields NaN).
inline double clampedAcos(double c) { return std::acos(c < -1.0 ? -1.0 : (c > 1.0 ? 1.0 : c)); }

// The same shapes for the NBV rater's inner loop, without acos and cos: fitted polynomials that
// agree with the formulas above within kShapeTolerance (about two ulps of 1). Where no
// polynomial of FittedPolynomial::kMaxDegree is that close (an angle's max near pi, where
// cos(k acos c) stops being smooth at c = -1), they evaluate the formulas themselves.
inline constexpr double kShapeTolerance = 4e-16;

// A fitted value clamped to the shape's range [0, 1].
inline double clampUnit(double f) { return f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f); }

// f(x, max) for x >= 0 (a distance from the ideal). cos(pi x / max) is even and entire in x, so
// a polynomial in x^2: fitted over x^2 in [0, max^2], it needs half the degree of a fit in x.
class RaisedCosineShape {
 public:
  // max > 0 and finite; throws std::invalid_argument otherwise.
  explicit RaisedCosineShape(double max);
  double operator()(double x) const {
    if (!(x < max_)) return 0.0;
    if (!fit_) return raisedCosine(x, max_);
    return clampUnit((*fit_)(x * x));
  }
  double max() const { return max_; }
  bool fitted() const { return fit_.has_value(); }
  int degree() const { return fit_ ? fit_->degree() : -1; }

 private:
  double max_;
  std::optional<FittedPolynomial> fit_;
};

// f(acos(c), max) as a function of the cosine c of the angle: the rater knows the cosines of
// ua's angle (to the optical axis) and un's (to the best line of sight). cos(k acos c) is even in
// the angle, so analytic in c on (-1, 1] (for integer k = pi / max a polynomial:
// f(acos c, pi / 4) = (2 c^2 - 1)^2), and a fit over [cos max, 1] converges fast.
class RaisedCosineOfCosine {
 public:
  // max in (0, pi]; throws std::invalid_argument otherwise.
  explicit RaisedCosineOfCosine(double max);
  double operator()(double c) const {
    if (!fit_) return raisedCosine(clampedAcos(c), max_);
    if (!(c > cos_max_)) return 0.0;
    c = c > 1.0 ? 1.0 : c;
    if (double_angle_square_) {
      const double w = 2 * c * c - 1;  // cos(2 acos c), in [0, 1] here
      return w * w;
    }
    return clampUnit((*fit_)(c));
  }
  // For max = pi / 4 (un's default) f is cos^2(2 acos c) = (2 c^2 - 1)^2: three operations
  // instead of the fit's Horner chain, which sits on the rater's longest dependency chain. Used
  // only when a dense check finds it within kShapeTolerance of the long-double formula.
  bool closedForm() const { return double_angle_square_; }
  double max() const { return max_; }
  bool fitted() const { return fit_.has_value(); }
  int degree() const { return fit_ ? fit_->degree() : -1; }

 private:
  double max_;
  double cos_max_;  // at or below it the angle is >= max and f is 0
  std::optional<FittedPolynomial> fit_;
  bool double_angle_square_ = false;
};

}  // namespace asr::nbv
