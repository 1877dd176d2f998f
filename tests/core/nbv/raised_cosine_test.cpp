// The rater's fitted shapes (core/nbv/raised_cosine.h) against the formulas they replace.
#include "core/nbv/raised_cosine.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"

namespace asr::nbv {
namespace {

// Within 1e-15 of raisedCosine(acos(c), max) on random cosines around [cos max, 1].
void expectMatchesFormula(const RaisedCosineOfCosine& f, double max) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> cosine(std::cos(max) - 0.05, 1.0 + 1e-12);
  for (int i = 0; i < 200000; ++i) {
    const double c = cosine(rng);
    ASSERT_NEAR(f(c), raisedCosine(clampedAcos(c), max), 1e-15) << "max " << max << ", c " << c;
  }
}

TEST(RaisedCosineOfCosine, MatchesTheFormulaForTheDefaultsAndOtherAngles) {
  for (double degrees : {5.0, 10.0, 22.5, 45.0, 60.0, 89.0, 90.0, 120.0}) {
    const double max = degToRad(degrees);
    const RaisedCosineOfCosine f(max);
    EXPECT_TRUE(f.fitted()) << degrees << " deg";
    expectMatchesFormula(f, max);
  }
}

TEST(RaisedCosineOfCosine, AnIntegerRatioGivesALowDegreePolynomial) {
  // f(acos c, pi / 4) = 1/2 + 1/2 cos(4 acos c) = (2 c^2 - 1)^2, degree 4.
  const RaisedCosineOfCosine f(kPi / 4);
  EXPECT_EQ(f.degree(), 4);
  EXPECT_NEAR(f(0.9), std::pow(2 * 0.81 - 1, 2), 1e-15);
  // ... which is evaluated in that closed form (45 degrees from the YAML edge too).
  EXPECT_TRUE(f.closedForm());
  EXPECT_TRUE(RaisedCosineOfCosine(degToRad(45)).closedForm());
  EXPECT_FALSE(RaisedCosineOfCosine(degToRad(44)).closedForm());
  EXPECT_EQ(f(1.0 + 1e-13), 1.0);
  EXPECT_EQ(f(std::cos(kPi / 4)), 0.0);
}

TEST(RaisedCosineOfCosine, EndsAndOutside) {
  const RaisedCosineOfCosine f(degToRad(10));
  EXPECT_NEAR(f(1.0), 1.0, 1e-15);
  EXPECT_LE(f(1.0 + 1e-13), 1.0);  // a rounded cosine above 1 counts as 1
  EXPECT_EQ(f(std::cos(degToRad(10))), 0.0);
  EXPECT_EQ(f(0.5), 0.0);
  EXPECT_EQ(f(-1.0), 0.0);
}

TEST(RaisedCosineOfCosine, NearPiKeepsTheFormula) {
  // cos(k acos c) is not smooth at c = -1 for non-integer k: no fit, the formula itself.
  const double max = degToRad(150);
  const RaisedCosineOfCosine f(max);
  EXPECT_FALSE(f.fitted());
  for (double c : {-1.0, -0.9, 0.0, 0.7, 1.0}) EXPECT_EQ(f(c), raisedCosine(clampedAcos(c), max));
}

TEST(RaisedCosineOfCosine, RejectsAnglesOutsideZeroToPi) {
  EXPECT_THROW(RaisedCosineOfCosine(0.0), std::invalid_argument);
  EXPECT_THROW(RaisedCosineOfCosine(kPi + 0.1), std::invalid_argument);
  EXPECT_THROW(RaisedCosineOfCosine(std::nan("")), std::invalid_argument);
}

TEST(RaisedCosineShape, MatchesTheFormula) {
  for (double max : {0.01, 0.55, 1.0, 20.0}) {
    const RaisedCosineShape f(max);
    EXPECT_TRUE(f.fitted());
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> x(0.0, 1.2 * max);
    for (int i = 0; i < 200000; ++i) {
      const double v = x(rng);
      ASSERT_NEAR(f(v), raisedCosine(v, max), 1e-15) << "max " << max << ", x " << v;
    }
    EXPECT_NEAR(f(0.0), 1.0, 1e-15);
    EXPECT_EQ(f(max), 0.0);
  }
  EXPECT_THROW(RaisedCosineShape(-1.0), std::invalid_argument);
  EXPECT_THROW(RaisedCosineShape{std::numeric_limits<double>::infinity()}, std::invalid_argument);
}

}  // namespace
}  // namespace asr::nbv
