#pragma once
// A smooth function on [lo, hi] replaced by the polynomial that interpolates it at Chebyshev
// points, for inner loops that would otherwise call acos and cos (core/nbv/raised_cosine.h).
//
// The fit runs in long double against a long-double reference and is accepted only when a
// dense check finds it within `tolerance` of the reference everywhere on [lo, hi]: a function
// steep in its variable (cos(k acos c) near c = 1) would lose many ulps to a single rounding of
// a node in double. The polynomial is fitted over the map x(t) = mid + t / inv_half with the
// double values that evaluation uses, so that map adds no error of that kind either. Where long
// double is no wider than double (valgrind's x87 emulation, some compilers), fits of steep
// functions fail the check and their callers use the formula instead.

#include <functional>
#include <optional>
#include <vector>

namespace asr::nbv {

class FittedPolynomial {
 public:
  using Reference = std::function<long double(long double)>;
  static constexpr int kMaxDegree = 40;

  // The lowest-degree fit (up to kMaxDegree) within `tolerance` of `reference` on [lo, hi], or
  // nothing when none is. Requires lo < hi.
  static std::optional<FittedPolynomial> fit(const Reference& reference, double lo, double hi,
                                             double tolerance);

  // The polynomial at x (meant for x in [lo, hi]); sum_k m_k t^k, t = (x - mid) inv_half,
  // evaluated as E(t^2) + t O(t^2): two independent Horner chains instead of one twice as long.
  // The Horner steps are written out (the switch falls through from the highest coefficient
  // down): a loop over them costs more in counting and in its exit branch than in arithmetic.
  double operator()(double x) const {
    const double t = (x - mid_) * inv_half_;
    const double t2 = t * t;
    const double* e = even_.data();
    const double* o = odd_.data();
    double even = 0.0, odd = 0.0;
    const auto step = [&](int i) {
      even = even * t2 + e[i];
      odd = odd * t2 + o[i];
    };
    const int n = static_cast<int>(even_.size());
    switch (n) {
      default:
        for (int i = n - 1; i >= 8; --i) step(i);
        [[fallthrough]];
      case 8:
        step(7);
        [[fallthrough]];
      case 7:
        step(6);
        [[fallthrough]];
      case 6:
        step(5);
        [[fallthrough]];
      case 5:
        step(4);
        [[fallthrough]];
      case 4:
        step(3);
        [[fallthrough]];
      case 3:
        step(2);
        [[fallthrough]];
      case 2:
        step(1);
        [[fallthrough]];
      case 1:
        step(0);
        [[fallthrough]];
      case 0:
        break;
    }
    return even + t * odd;
  }

  int degree() const { return degree_; }

 private:
  FittedPolynomial() = default;
  double mid_ = 0;
  double inv_half_ = 0;
  int degree_ = 0;
  // m_0, m_2, ... and m_1, m_3, ... of t^k, the shorter padded with a leading 0
  std::vector<double> even_, odd_;
};

}  // namespace asr::nbv
