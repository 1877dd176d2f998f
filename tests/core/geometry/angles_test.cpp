#include "core/geometry/angles.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace asr {
namespace {

constexpr double kEps = 1e-12;

TEST(WrapToPi, KeepsValuesInsideTheRange) {
  EXPECT_DOUBLE_EQ(wrapToPi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapToPi(1.0), 1.0);
  EXPECT_DOUBLE_EQ(wrapToPi(-1.0), -1.0);
}

TEST(WrapToPi, PiAndMinusPiBothGivePi) {
  EXPECT_EQ(wrapToPi(kPi), kPi);
  EXPECT_EQ(wrapToPi(-kPi), kPi);
  EXPECT_NEAR(wrapToPi(3.0 * kPi), kPi, kEps);
  EXPECT_NEAR(wrapToPi(-3.0 * kPi), kPi, kEps);
}

TEST(WrapToPi, JustPastPiWrapsToNegative) {
  EXPECT_NEAR(wrapToPi(kPi + 0.1), -kPi + 0.1, kEps);
  EXPECT_NEAR(wrapToPi(-kPi - 0.1), kPi - 0.1, kEps);
}

TEST(WrapToPi, MultiplesOfTwoPiGiveZero) {
  for (int k = -5; k <= 5; ++k) EXPECT_NEAR(wrapToPi(k * kTwoPi), 0.0, kEps) << k;
  EXPECT_NEAR(wrapToPi(kTwoPi + 0.5), 0.5, kEps);
}

TEST(WrapToPi, HugeValuesLandInRange) {
  for (double a : {1e10, -1e10, 1e300, -1e300}) {
    const double r = wrapToPi(a);
    EXPECT_GT(r, -kPi) << a;
    EXPECT_LE(r, kPi) << a;
  }
}

TEST(WrapToPi, NanPassesThrough) {
  EXPECT_TRUE(std::isnan(wrapToPi(std::numeric_limits<double>::quiet_NaN())));
}

TEST(WrapToTwoPi, WrapsIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrapToTwoPi(0.0), 0.0);
  EXPECT_EQ(wrapToTwoPi(kTwoPi), 0.0);
  EXPECT_NEAR(wrapToTwoPi(-kTwoPi), 0.0, kEps);
  EXPECT_NEAR(wrapToTwoPi(-0.5), kTwoPi - 0.5, kEps);
  EXPECT_NEAR(wrapToTwoPi(kTwoPi + 0.5), 0.5, kEps);
  EXPECT_EQ(wrapToTwoPi(kPi), kPi);
  EXPECT_NEAR(wrapToTwoPi(-kPi), kPi, kEps);
}

TEST(WrapToTwoPi, TinyNegativeStaysBelowTwoPi) {
  const double r = wrapToTwoPi(-1e-300);
  EXPECT_GE(r, 0.0);
  EXPECT_LT(r, kTwoPi);
}

TEST(WrapToTwoPi, HugeValuesAndNan) {
  for (double a : {1e10, -1e10, 1e300, -1e300}) {
    const double r = wrapToTwoPi(a);
    EXPECT_GE(r, 0.0) << a;
    EXPECT_LT(r, kTwoPi) << a;
  }
  EXPECT_TRUE(std::isnan(wrapToTwoPi(std::numeric_limits<double>::quiet_NaN())));
}

TEST(AngleDifference, TakesTheShortWayRound) {
  EXPECT_NEAR(angleDifference(degToRad(10), degToRad(350)), degToRad(20), kEps);
  EXPECT_NEAR(angleDifference(degToRad(350), degToRad(10)), degToRad(-20), kEps);
  EXPECT_NEAR(angleDifference(degToRad(90), degToRad(-90)), kPi, kEps);
  EXPECT_NEAR(angleDifference(1.0, 1.0), 0.0, kEps);
  EXPECT_TRUE(std::isnan(angleDifference(std::numeric_limits<double>::quiet_NaN(), 0.0)));
}

TEST(DegRad, ConvertBothWaysAtCompileTime) {
  static_assert(degToRad(180.0) == kPi);
  static_assert(radToDeg(kPi) == 180.0);
  EXPECT_NEAR(degToRad(30.0), kPi / 6.0, kEps);
  EXPECT_NEAR(radToDeg(degToRad(-123.4)), -123.4, 1e-10);
}

}  // namespace
}  // namespace asr
