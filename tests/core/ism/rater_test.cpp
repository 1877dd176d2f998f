#include "core/ism/rater.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace asr::ism {
namespace {

constexpr double kB = 0.1;
constexpr double kTheta = std::numbers::pi / 6;

TEST(RaterTest, AcceptanceThresholds) {
  const Rater rater(RaterType::Simple, kB, kTheta);
  EXPECT_TRUE(rater.acceptsDistanceSquared(0.75 * kB * kB));
  EXPECT_FALSE(rater.acceptsDistanceSquared(0.75 * kB * kB * 1.0001));
  // |dot| of unit quaternions = cos(angle / 2)
  EXPECT_TRUE(rater.acceptsAbsDot(std::cos(0.5 * kTheta * 0.999)));
  EXPECT_FALSE(rater.acceptsAbsDot(std::cos(0.5 * kTheta * 1.001)));
}

TEST(RaterTest, SimpleRaterGivesTheFullWeight) {
  const Rater rater(RaterType::Simple, kB, kTheta);
  EXPECT_EQ(rater.rate(1.0, 0.7 * kB * kB, 0.9 * kTheta), 1.0);
  EXPECT_EQ(rater.rate(4.0, 0.0, 0.0), 4.0);
}

TEST(RaterTest, ApoRaterFormula) {
  const Rater rater(RaterType::Apo, kB, kTheta);
  // a perfect back-projection keeps the weight
  EXPECT_NEAR(rater.rate(3.0, 0.0, 0.0), 3.0, 1e-12);
  // at the acceptance limits both scores are 0.5: w - 1 + 0.25
  EXPECT_NEAR(rater.rate(1.0, 0.75 * kB * kB, kTheta), 0.25, 1e-6);
  EXPECT_NEAR(apoPositionScore(0.75 * kB * kB, kB), 0.5, 1e-6);
  EXPECT_NEAR(apoOrientationScore(kTheta, kTheta), 0.5, 1e-12);
  EXPECT_EQ(apoOrientationScore(2.0 * kTheta, kTheta), 0.0);
  const double d2 = 0.01 * 0.01;
  const double angle = 0.1;
  const double expected = 2.0 - 1.0 +
                          std::exp(-d2 / (2 * std::pow(0.735534 * kB, 2))) *
                              (0.5 + 0.5 * std::cos(std::numbers::pi * angle / (2 * kTheta)));
  EXPECT_NEAR(rater.rate(2.0, d2, angle), expected, 1e-12);
}

TEST(RaterTest, RejectsBadParameters) {
  EXPECT_THROW(Rater(RaterType::Simple, 0.0, kTheta), std::invalid_argument);
  EXPECT_THROW(Rater(RaterType::Simple, kB, 0.0), std::invalid_argument);
  EXPECT_THROW(Rater(RaterType::Simple, kB, 4.0), std::invalid_argument);
}

}  // namespace
}  // namespace asr::ism
