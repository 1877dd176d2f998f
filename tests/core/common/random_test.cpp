// The platform-stable draws of core/common/random.h. The known sequences below were computed once
// with this implementation (GCC 12, libstdc++) and pin the numbers: any compiler and standard
// library must reproduce them exactly for the same seed (docs/conventions.md, "Random draws").
#include "core/common/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace asr {
namespace {

// True when `rng` has consumed exactly `outputs` outputs more than `before`.
bool consumed(const std::mt19937_64& rng, std::mt19937_64 before, unsigned long long outputs) {
  before.discard(outputs);
  return rng == before;
}

// The standard fixes std::mt19937_64 exactly ([rand.predef]): its 10000th output from the default
// seed is 9981545732273789042. Everything below rests on that.
TEST(Random, TheEngineIsTheStandardOne) {
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
  std::mt19937_64 seeded(42);
  EXPECT_EQ(seeded(), 13930160852258120406ULL);
  EXPECT_EQ(seeded(), 11788048577503494824ULL);
  EXPECT_EQ(seeded(), 13874630024467741450ULL);
}

TEST(Random, Uniform01KnownSequence) {
  std::mt19937_64 rng(42);
  const std::array<double, 5> expected{0x1.82a3befaddcbcp-1, 0x1.472f1f73724ap-1,
                                       0x1.81192cfe1cbcfp-1, 0x1.171621fc50d68p-3,
                                       0x1.ce79451c9a6c3p-1};
  for (const double e : expected) EXPECT_EQ(uniform01(rng), e);
}

TEST(Random, Uniform01IsTheTop53BitsOfOneOutput) {
  std::mt19937_64 rng(5), raw(5);
  for (int i = 0; i < 1000; ++i) {
    const double u = uniform01(rng);
    EXPECT_EQ(u, static_cast<double>(raw() >> 11) * 0x1.0p-53);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  EXPECT_EQ(rng, raw);
}

TEST(Random, UniformKnownSequence) {
  std::mt19937_64 rng(42);
  const std::array<double, 5> expected{0x1.c6995d732a7d6p+0, 0x1.31f5cea09db9p+0,
                                       0x1.c2bef07b47d86p+0, -0x1.51922ac24d79fp+0,
                                       0x1.42179663c1074p+1};
  for (const double e : expected) EXPECT_EQ(uniform(rng, -2.0, 3.0), e);
}

TEST(Random, UniformStaysInItsRangeAndIsLoPlusTheScaledUnit) {
  std::mt19937_64 rng(9), copy(9);
  double sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = uniform(rng, -0.5, 2.5);
    EXPECT_EQ(x, -0.5 + 3.0 * uniform01(copy));
    ASSERT_GE(x, -0.5);
    ASSERT_LT(x, 2.5);
    sum += x;
  }
  EXPECT_NEAR(sum / n, 1.0, 0.01);  // sd of the mean: 3 / sqrt(12 n) ~ 0.003
  const std::mt19937_64 before = rng;
  EXPECT_EQ(uniform(rng, 1.25, 1.25), 1.25);
  EXPECT_TRUE(consumed(rng, before, 1));
}

TEST(Random, UniformRejectsBadRanges) {
  std::mt19937_64 rng(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(uniform(rng, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(uniform(rng, nan, 1.0), std::invalid_argument);
  EXPECT_THROW(uniform(rng, 0.0, nan), std::invalid_argument);
  EXPECT_THROW(uniform(rng, 0.0, inf), std::invalid_argument);
  EXPECT_THROW(uniform(rng, -inf, 0.0), std::invalid_argument);
}

TEST(Random, UniformIndexKnownSequence) {
  std::mt19937_64 rng(42);
  const std::array<std::size_t, 10> expected{6, 4, 0, 2, 1, 8, 6, 4, 0, 7};
  for (const std::size_t e : expected) EXPECT_EQ(uniformIndex(rng, 10), e);
}

// Away from the rejected top remainder (probability < n / 2^64 for small n) it is rng() % n:
// the random NBV problems, drawn with rng() % n before, keep their numbers.
TEST(Random, UniformIndexIsTheRemainderOfOneOutput) {
  std::mt19937_64 rng(13), raw(13);
  for (std::size_t n = 1; n < 200; ++n) EXPECT_EQ(uniformIndex(rng, n), raw() % n) << n;
  EXPECT_EQ(rng, raw);
}

// n = 3 * 2^62: 2^64 mod n = 2^62, so the top quarter of the outputs is drawn again.
TEST(Random, UniformIndexRejectsTheTopRemainder) {
  const std::uint64_t n = 3ULL << 62;
  const std::uint64_t last = std::numeric_limits<std::uint64_t>::max() - (1ULL << 62);
  std::mt19937_64 rng(21), raw(21);
  int rejected = 0;
  const int draws = 2000;
  for (int i = 0; i < draws; ++i) {
    std::uint64_t x = raw();
    while (x > last) {
      ++rejected;
      x = raw();
    }
    ASSERT_EQ(uniformIndex(rng, n), x % n);
  }
  EXPECT_EQ(rng, raw);
  EXPECT_NEAR(rejected, draws / 3.0, 150);  // a quarter of all outputs; sd ~ 30
}

TEST(Random, UniformIndexReachesEveryIndexEquallyOften) {
  std::mt19937_64 rng(17);
  const std::size_t n = 7;
  const int draws = 70000;
  std::vector<int> count(n, 0);
  for (int i = 0; i < draws; ++i) {
    const std::size_t k = uniformIndex(rng, n);
    ASSERT_LT(k, n);
    ++count[k];
  }
  double chi2 = 0;
  const double expected = static_cast<double>(draws) / n;
  for (const int c : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 22.46);  // chi-square, 6 degrees of freedom, p = 0.001
}

TEST(Random, UniformIndexOfOneIsZeroAndDrawsOnce) {
  std::mt19937_64 rng(3);
  const std::mt19937_64 before = rng;
  EXPECT_EQ(uniformIndex(rng, 1), 0U);
  EXPECT_TRUE(consumed(rng, before, 1));
  EXPECT_THROW(uniformIndex(rng, 0), std::invalid_argument);
}

TEST(Random, UniformIntKnownSequence) {
  std::mt19937_64 rng(42);
  const std::array<int, 10> expected{3, 0, 2, 1, 3, 3, 1, -3, 1, 0};
  for (const int e : expected) EXPECT_EQ(uniformInt(rng, -3, 3), e);
}

TEST(Random, UniformIntIncludesBothEnds) {
  std::mt19937_64 rng(8);
  std::map<int, int> count;
  for (int i = 0; i < 5000; ++i) {
    const int k = uniformInt(rng, -2, 2);
    ASSERT_GE(k, -2);
    ASSERT_LE(k, 2);
    ++count[k];
  }
  EXPECT_EQ(count.size(), 5U);
  for (const auto& [k, c] : count) EXPECT_NEAR(c, 1000, 150) << k;
  EXPECT_EQ(uniformInt(rng, 4, 4), 4);
  for (int i = 0; i < 100; ++i) {  // the whole range of int: 2^32 values
    const int k = uniformInt(rng, INT_MIN, INT_MAX);
    EXPECT_GE(k, INT_MIN);
    EXPECT_LE(k, INT_MAX);
  }
  EXPECT_THROW(uniformInt(rng, 1, 0), std::invalid_argument);
}

TEST(Random, StandardNormalKnownSequence) {
  std::mt19937_64 rng(42);
  const std::array<double, 5> expected{-0x1.13c1b5ffc24acp+0, 0x1.183273ea220c2p+0,
                                       0x1.cb7388d1af94dp+0, -0x1.d3021182b3742p-1,
                                       -0x1.3c0fd70de384bp-1};
  // log and cos come from the math library: allow a few ulps there, exact elsewhere.
  for (const double e : expected) EXPECT_DOUBLE_EQ(standardNormal(rng), e);
}

TEST(Random, StandardNormalIsBoxMullerOnTwoOutputs) {
  std::mt19937_64 rng(4), copy(4);
  for (int i = 0; i < 1000; ++i) {
    const double u1 = 1.0 - uniform01(copy);
    const double u2 = uniform01(copy);
    EXPECT_EQ(standardNormal(rng),
              std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2));
  }
  EXPECT_EQ(rng, copy);
}

TEST(Random, NormalKnownSequence) {
  std::mt19937_64 rng(42);
  const std::array<double, 5> expected{0x1.d87c94007b6a8p-2, 0x1.8c1939f511061p+0,
                                       0x1.e5b9c468d7ca6p+0, 0x1.167ef73ea645fp-1,
                                       0x1.61f814790e3dap-1};
  for (const double e : expected) EXPECT_DOUBLE_EQ(normal(rng, 1.0, 0.5), e);
}

TEST(Random, NormalHasItsMeanAndVariance) {
  std::mt19937_64 rng(7);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = normal(rng, 2.0, 0.5);
    ASSERT_TRUE(std::isfinite(x));
    const double d = x - 2.0;
    sum += d, sum2 += d * d, sum4 += d * d * d * d;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);  // sd of the mean: 0.5 / sqrt(n) ~ 0.0011
  EXPECT_NEAR(sum2 / n, 0.25, 0.005);
  EXPECT_NEAR(sum4 / n / (0.25 * 0.25), 3.0, 0.1);  // a normal's kurtosis
}

TEST(Random, NormalDrawsTwoOutputsAlsoForZeroSigma) {
  std::mt19937_64 rng(2);
  std::mt19937_64 before = rng;
  normal(rng, 0.0, 1.0);
  EXPECT_TRUE(consumed(rng, before, 2));
  before = rng;
  EXPECT_EQ(normal(rng, 3.5, 0.0), 3.5);
  EXPECT_TRUE(consumed(rng, before, 2));
}

TEST(Random, NormalRejectsBadParameters) {
  std::mt19937_64 rng(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(normal(rng, 0.0, -0.1), std::invalid_argument);
  EXPECT_THROW(normal(rng, 0.0, nan), std::invalid_argument);
  EXPECT_THROW(normal(rng, 0.0, inf), std::invalid_argument);
  EXPECT_THROW(normal(rng, nan, 1.0), std::invalid_argument);
}

TEST(Random, BernoulliKnownSequence) {
  std::mt19937_64 rng(42);
  const std::array<bool, 10> expected{false, false, false, true, false,
                                      true,  false, false, true, false};
  for (const bool e : expected) EXPECT_EQ(bernoulli(rng, 0.3), e);
}

TEST(Random, BernoulliHitsItsProbabilityAndDrawsOnce) {
  std::mt19937_64 rng(6);
  int hits = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) hits += bernoulli(rng, 0.3);
  EXPECT_NEAR(static_cast<double>(hits) / n, 0.3, 0.006);  // sd ~ 0.0015
  for (int i = 0; i < 1000; ++i) {
    std::mt19937_64 before = rng;
    EXPECT_FALSE(bernoulli(rng, 0.0));
    EXPECT_TRUE(consumed(rng, before, 1));
    before = rng;
    EXPECT_TRUE(bernoulli(rng, 1.0));
    EXPECT_TRUE(consumed(rng, before, 1));
  }
  EXPECT_THROW(bernoulli(rng, -0.01), std::invalid_argument);
  EXPECT_THROW(bernoulli(rng, 1.01), std::invalid_argument);
  EXPECT_THROW(bernoulli(rng, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(Random, DiscreteIndexKnownSequence) {
  std::mt19937_64 rng(42);
  const std::vector<double> weights{1, 0, 3, 0.5};
  const std::array<std::size_t, 10> expected{2, 2, 2, 0, 3, 0, 2, 2, 2, 2};
  for (const std::size_t e : expected) EXPECT_EQ(discreteIndex(rng, weights), e);
}

TEST(Random, DiscreteIndexIsProportionalToTheWeightsAndSkipsZeros) {
  std::mt19937_64 rng(10);
  const std::vector<double> weights{0, 1, 0, 3, 0.5, 0};
  const double sum = 4.5;
  const int n = 90000;
  std::vector<int> count(weights.size(), 0);
  for (int i = 0; i < n; ++i) {
    const std::mt19937_64 before = rng;
    ++count[discreteIndex(rng, weights)];
    ASSERT_TRUE(consumed(rng, before, 1));
  }
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] == 0)
      EXPECT_EQ(count[i], 0) << i;
    else
      EXPECT_NEAR(static_cast<double>(count[i]) / n, weights[i] / sum, 0.01) << i;
  }
  const std::vector<double> one{0, 0, 2.5};
  for (int i = 0; i < 100; ++i) EXPECT_EQ(discreteIndex(rng, one), 2U);
}

// The uniform01 ranges: index i is chosen for u * sum in [running sum before i, running sum).
TEST(Random, DiscreteIndexSplitsTheUnitIntervalByTheRunningSum) {
  std::mt19937_64 rng(12), copy(12);
  const std::vector<double> weights{2, 1, 1};
  for (int i = 0; i < 1000; ++i) {
    const double x = uniform01(copy) * 4;
    const std::size_t expected = x < 2 ? 0 : x < 3 ? 1 : 2;
    EXPECT_EQ(discreteIndex(rng, weights), expected);
  }
}

TEST(Random, DiscreteIndexRejectsBadWeights) {
  std::mt19937_64 rng(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double big = std::numeric_limits<double>::max();
  using W = std::vector<double>;
  EXPECT_THROW(discreteIndex(rng, W{}), std::invalid_argument);
  EXPECT_THROW(discreteIndex(rng, W{0, 0}), std::invalid_argument);
  EXPECT_THROW(discreteIndex(rng, W{1, -0.5}), std::invalid_argument);
  EXPECT_THROW(discreteIndex(rng, W{1, nan}), std::invalid_argument);
  EXPECT_THROW(discreteIndex(rng, W{1, inf}), std::invalid_argument);
  EXPECT_THROW(discreteIndex(rng, W{big, big}), std::invalid_argument);  // the sum overflows
}

TEST(Random, ShuffleKnownSequence) {
  std::mt19937_64 rng(42);
  std::array<int, 10> a{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  shuffle(rng, a);
  EXPECT_EQ(a, (std::array<int, 10>{1, 7, 9, 0, 3, 8, 4, 2, 5, 6}));
}

TEST(Random, ShuffleIsAPermutationAndReachesEveryOrderEquallyOften) {
  std::mt19937_64 rng(14);
  std::vector<int> big(500);
  std::iota(big.begin(), big.end(), 0);
  std::vector<int> shuffled = big;
  shuffle(rng, shuffled);
  EXPECT_NE(shuffled, big);
  std::vector<int> sorted = shuffled;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, big);

  std::map<std::vector<int>, int> count;
  const int n = 60000;
  for (int i = 0; i < n; ++i) {
    std::vector<int> v{0, 1, 2};
    shuffle(rng, v);
    ++count[v];
  }
  EXPECT_EQ(count.size(), 6U);
  for (const auto& [order, c] : count) EXPECT_NEAR(c, n / 6, 400);  // sd ~ 91
}

TEST(Random, ShuffleOfFewerThanTwoElementsDrawsNothing) {
  std::mt19937_64 rng(15);
  const std::mt19937_64 before = rng;
  std::vector<int> none;
  shuffle(rng, none);
  std::vector<int> one{7};
  shuffle(rng, one);
  EXPECT_EQ(one, std::vector<int>{7});
  EXPECT_EQ(rng, before);
  std::vector<int> ten(10);
  shuffle(rng, ten);
  EXPECT_TRUE(consumed(rng, before, 9));  // one uniformIndex per element after the first
}

}  // namespace
}  // namespace asr
