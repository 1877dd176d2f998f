#include "core/nbv/fitted_polynomial.h"

#include <cmath>

#include <gtest/gtest.h>

namespace asr::nbv {
namespace {

TEST(FittedPolynomial, RecoversAPolynomialWithItsDegree) {
  const auto cubic = [](long double x) { return 3 * x * x * x - x + 0.5L; };
  const auto p = FittedPolynomial::fit(cubic, -2.0, 3.0, 1e-13);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->degree(), 3);
  for (double x : {-2.0, -0.3, 0.0, 1.7, 3.0})
    EXPECT_NEAR((*p)(x), static_cast<double>(cubic(x)), 1e-13) << x;
}

TEST(FittedPolynomial, FitsASmoothFunctionToRounding) {
  const auto f = [](long double x) { return std::exp(-x * x); };
  const auto p = FittedPolynomial::fit(f, -1.0, 1.5, 1e-15);
  ASSERT_TRUE(p.has_value());
  EXPECT_LE(p->degree(), FittedPolynomial::kMaxDegree);
  for (int i = 0; i <= 1000; ++i) {
    const double x = -1.0 + 2.5 * i / 1000;
    EXPECT_NEAR((*p)(x), std::exp(-x * x), 2e-15) << x;
  }
}

TEST(FittedPolynomial, RefusesWhatNoPolynomialOfItsDegreeMatches) {
  // |x| has a kink: Chebyshev interpolation converges only like 1 / degree.
  const auto kink = [](long double x) { return std::abs(x); };
  EXPECT_FALSE(FittedPolynomial::fit(kink, -1.0, 1.0, 1e-12).has_value());
}

}  // namespace
}  // namespace asr::nbv
