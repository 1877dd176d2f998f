#include "core/evaluation/seeded_draws.h"

#include <gtest/gtest.h>

#include <set>

namespace asr::evaluation {
namespace {

TEST(SeededDraws, SameSeedSameDraws) {
  std::mt19937_64 a(7), b(7);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(uniform01(a), uniform01(b));
    EXPECT_EQ(uniformInDisc(a, 0.3), uniformInDisc(b, 0.3));
  }
}

TEST(SeededDraws, DrawsStayInTheirRanges) {
  std::mt19937_64 rng(1);
  int negative = 0;
  for (int i = 0; i < 5000; ++i) {
    const double u = uniform01(rng);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_LE(uniformInDisc(rng, 0.04).norm(), 0.04);
    const double a = signedAngle(rng, 0.2, 0.4);
    EXPECT_GE(std::abs(a), 0.2);
    EXPECT_LE(std::abs(a), 0.4);
    negative += a < 0;
    const int k = uniformIndex(rng, 3);
    EXPECT_GE(k, 0);
    EXPECT_LT(k, 3);
  }
  EXPECT_GT(negative, 2000);  // both signs, about equally often
  EXPECT_LT(negative, 3000);
}

TEST(SeededDraws, DiscPointsAreUniformOverTheArea) {
  std::mt19937_64 rng(3);
  int inner = 0;  // inside half the radius: a quarter of the area
  const int n = 20000;
  for (int i = 0; i < n; ++i) inner += uniformInDisc(rng, 1.0).norm() < 0.5;
  EXPECT_NEAR(static_cast<double>(inner) / n, 0.25, 0.015);
}

TEST(SeededDraws, VariantSeedsDifferAndFitInADouble) {
  std::set<std::uint64_t> seen;
  for (int v = 0; v < 1000; ++v) {
    const std::uint64_t s = variantSeed(1, v);
    EXPECT_LT(s, std::uint64_t{1} << 53);
    EXPECT_TRUE(seen.insert(s).second) << v;
  }
  EXPECT_NE(variantSeed(1, 0), variantSeed(2, 0));
  EXPECT_EQ(variantSeed(5, 9), variantSeed(5, 9));
}

}  // namespace
}  // namespace asr::evaluation
