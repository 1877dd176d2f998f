#include "core/nbv/fitted_polynomial.h"

#include <algorithm>
#include <cmath>

namespace asr::nbv {
namespace {

using Real = long double;
constexpr Real kPiL = 3.141592653589793238462643383279502884L;
constexpr int kCheckPoints = 1024;
// Chebyshev coefficients whose sum (their largest effect, |T_k| <= 1) stays below this, relative
// to the function's magnitude (at least 1), are dropped from the end: they add nothing but work.
constexpr Real kNegligible = 2e-17L;

}  // namespace

std::optional<FittedPolynomial> FittedPolynomial::fit(const Reference& reference, double lo,
                                                      double hi, double tolerance) {
  FittedPolynomial p;
  p.mid_ = 0.5 * (lo + hi);
  p.inv_half_ = 2.0 / (hi - lo);
  // Interpolation at the n Chebyshev points of the first kind gives the coefficients directly;
  // T_k at the points by the recurrence T_k+1 = 2 t T_k - T_k-1 (no large cosine arguments).
  const int n = kMaxDegree + 1;
  std::vector<Real> values(n), nodes(n), t_prev(n, 1), t_cur(n), cheb(n, 0);
  for (int j = 0; j < n; ++j) {
    nodes[j] = std::cos(kPiL * (j + 0.5L) / n);
    values[j] = reference(Real(p.mid_) + nodes[j] / Real(p.inv_half_));
    t_cur[j] = nodes[j];
  }
  for (int k = 0; k < n; ++k) {
    Real sum = 0;
    for (int j = 0; j < n; ++j) sum += values[j] * (k == 0 ? 1 : t_cur[j]);
    cheb[k] = (k == 0 ? 1 : 2) * sum / n;
    if (k == 0) continue;
    for (int j = 0; j < n; ++j) {
      const Real next = 2 * nodes[j] * t_cur[j] - t_prev[j];
      t_prev[j] = t_cur[j];
      t_cur[j] = next;
    }
  }
  Real scale = 1;
  for (const Real v : values) scale = std::max(scale, std::abs(v));
  Real tail = 0;
  while (cheb.size() > 1 && tail + std::abs(cheb.back()) <= kNegligible * scale) {
    tail += std::abs(cheb.back());
    cheb.pop_back();
  }
  // The same polynomial in powers of t; the power coefficients of T_k follow the recurrence too.
  const std::size_t degree = cheb.size() - 1;
  std::vector<Real> power(degree + 1, 0), previous(degree + 1, 0), current(degree + 1, 0),
      next(degree + 1, 0);
  previous[0] = 1;
  if (degree >= 1) current[1] = 1;
  power[0] = cheb[0];
  for (std::size_t k = 1; k <= degree; ++k) {
    for (std::size_t i = 0; i <= degree; ++i) power[i] += cheb[k] * current[i];
    std::fill(next.begin(), next.end(), 0);
    for (std::size_t i = 0; i < degree; ++i) next[i + 1] = 2 * current[i];
    for (std::size_t i = 0; i <= degree; ++i) next[i] -= previous[i];
    std::swap(previous, current);
    std::swap(current, next);
  }
  p.degree_ = static_cast<int>(degree);
  p.even_.assign(degree / 2 + 1, 0.0);
  p.odd_.assign(degree / 2 + 1, 0.0);
  for (std::size_t i = 0; i <= degree; ++i)
    (i % 2 == 0 ? p.even_ : p.odd_)[i / 2] = static_cast<double>(power[i]);

  // Dense check, both ends included.
  for (int i = 0; i <= kCheckPoints; ++i) {
    const double x = i == kCheckPoints ? hi : lo + (hi - lo) * i / kCheckPoints;
    if (!(std::abs(Real(p(x)) - reference(x)) <= tolerance)) return std::nullopt;
  }
  return p;
}

}  // namespace asr::nbv
