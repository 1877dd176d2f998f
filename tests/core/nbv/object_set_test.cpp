// The power-set search and the exact per-type search choose the same object set with the same
// reward (docs/original-system.md, NBV object-type subsets), on random scores and on whole random
// problems; hand values of the three reward forms.
#include <random>

#include <gtest/gtest.h>

#include "core/nbv/nbv_estimator.h"
#include "core/nbv/object_set.h"
#include "core/nbv/random_problem.h"

namespace asr::nbv {
namespace {

// Every third trial draws utilities and runtimes from two values each, so that sets tie and
// the sum form's branch and bound must still return the power set's choice.
TEST(ObjectSet, PerTypeEqualsPowerSetOnRandomScores) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 5.0), run(1.0, 6.0), move(0.0, 156.0);
  for (Aggregation a : {Aggregation::WeightedSum, Aggregation::MeanTimesInverseCost,
                        Aggregation::SumTimesInverseCost}) {
    int multi = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      std::vector<TypeScore> scores;
      const int n = 1 + static_cast<int>(rng() % 8);
      const bool discrete = trial % 3 == 0;
      double total = 0, u_all = 0;
      for (int t = 0; t < n; ++t) {
        const double ut = discrete ? 1.0 + static_cast<double>(rng() % 2) : u(rng);
        const double rt = discrete ? 3.0 * (1.0 + static_cast<double>(rng() % 2)) : run(rng);
        scores.push_back(TypeScore{t, ut, 1 + static_cast<int>(rng() % 20), rt});
        total += scores.back().runtime_s;
        u_all += scores.back().utility_sum;
      }
      total += run(rng);  // a target type that is not in this view
      NbvParameters p;
      p.aggregation = a;
      const double wm = move(rng), u_max = u_all * 1.5;
      p.object_set_search = ObjectSetSearch::PowerSet;
      const ObjectSetChoice full = chooseObjectSet(scores, wm, total, u_max, p);
      p.object_set_search = ObjectSetSearch::PerType;
      const ObjectSetChoice fast = chooseObjectSet(scores, wm, total, u_max, p);
      ASSERT_EQ(full.types, fast.types) << toString(a) << " trial " << trial;
      ASSERT_EQ(full.reward, fast.reward);
      // The mean of a union never exceeds its best member's mean: one type always wins.
      if (a == Aggregation::MeanTimesInverseCost) {
        ASSERT_EQ(fast.types.size(), 1u);
      }
      multi += fast.types.size() > 1;
    }
    // Under the two sum forms several types win in many views.
    if (a != Aggregation::MeanTimesInverseCost) {
      EXPECT_GT(multi, 200) << toString(a);
    }
  }
}

TEST(ObjectSet, WeightedSumTakesEveryTypeWithPositiveGain) {
  NbvParameters p;  // w_U 60, w_Rec 10
  p.aggregation = Aggregation::WeightedSum;
  // Gains with U_max 10, total runtime 9: 60*5/10 - 10*3/9 > 0, 60*0.1/10 - 10*3/9 < 0.
  const std::vector<TypeScore> s{{0, 5.0, 3, 3.0}, {1, 0.1, 1, 3.0}, {2, 4.0, 2, 3.0}};
  const ObjectSetChoice c = chooseObjectSet(s, 100, 9.0, 10.0, p);
  EXPECT_EQ(c.types, (std::vector<int>{0, 2}));
  EXPECT_NEAR(c.utility, 9.0, 1e-15);
  EXPECT_NEAR(c.recognition, 1.0 - 6.0 / 9.0, 1e-15);
  EXPECT_NEAR(c.reward, (60 * 0.9 + 100 + 10 * (1.0 / 3.0)) / 216.0, 1e-14);
}

// Paper Algo. 2 line 9: r = (sum U_t / sum n_t) * (wm + w_Rec io) / (N - w_U), with defaults
// N - w_U = 135 + max(1, 1) + 10 + 10 = 156. Here wm = 6, total runtime 10 (2 s of it for a
// type not in the view). By hand:
//   {0}:    mean 1.5/3 = 0.5,   io = 1 - 1/10 = 0.9, r = 0.5 * (6 + 9) / 156 = 7.5 / 156
//   {1}:    mean 0.8/1 = 0.8,   io = 1 - 7/10 = 0.3, r = 0.8 * (6 + 3) / 156 = 7.2 / 156
//   {0, 1}: mean 2.3/4 = 0.575, io = 1 - 8/10 = 0.2, r = 0.575 * (6 + 2) / 156 = 4.6 / 156
// so the lower mean of type 0 wins through its cheaper recognition.
TEST(ObjectSet, MeanTimesInverseCostMatchesHandValues) {
  NbvParameters p;
  p.aggregation = Aggregation::MeanTimesInverseCost;
  const std::vector<TypeScore> s{{0, 1.5, 3, 1.0}, {1, 0.8, 1, 7.0}};
  const double wm = 6, total = 10, u_max = 123;  // u_max is ignored by the mean form
  struct Expected {
    std::uint64_t mask;
    double utility, recognition, reward;
  };
  for (const Expected& e : {Expected{1, 0.5, 0.9, 7.5 / 156}, Expected{2, 0.8, 0.3, 7.2 / 156},
                            Expected{3, 0.575, 0.2, 4.6 / 156}}) {
    double utility = -1, recognition = -1;
    EXPECT_NEAR(rewardOf(s, e.mask, wm, total, u_max, p, &utility, &recognition), e.reward, 1e-15)
        << "mask " << e.mask;
    EXPECT_NEAR(utility, e.utility, 1e-15) << "mask " << e.mask;
    EXPECT_NEAR(recognition, e.recognition, 1e-15) << "mask " << e.mask;
  }
  for (ObjectSetSearch search : {ObjectSetSearch::PerType, ObjectSetSearch::PowerSet}) {
    p.object_set_search = search;
    const ObjectSetChoice c = chooseObjectSet(s, wm, total, u_max, p);
    EXPECT_EQ(c.types, std::vector<int>{0}) << toString(search);
    EXPECT_NEAR(c.utility, 0.5, 1e-15);
    EXPECT_NEAR(c.recognition, 0.9, 1e-15);
    EXPECT_NEAR(c.reward, 7.5 / 156, 1e-15);
  }
}

// The default SumTimesInverseCost, r = (sum U_t / U_max) (wm + w_Rec io) / 156 (135 + max(1, 1)
// + 10 + 10). Two target types in the view with 3 s runtimes and a third not in it, so the total
// runtime is 9 s and io = 1 - 3/9 = 2/3 for one type, 1 - 6/9 = 1/3 for both; U_max = 10.
// Near view (wm = 100), type 0 with U = 3 over 4 poses, type 1 with U = 2 over 2 poses:
//   {0}:    0.3 * (100 + 20/3) / 156 = 32 / 156
//   {1}:    0.2 * (100 + 20/3) / 156 = 21.33 / 156
//   {0, 1}: 0.5 * (100 + 10/3) / 156 = 51.67 / 156  <- the pair wins
// while the mean picks type 1 alone: means 0.75, 1.0 and 5/6, rewards 80, 106.67 and 86.11 / 156.
TEST(ObjectSet, SumTimesInverseCostSearchesTwoTypesWhenBothAddUtility) {
  NbvParameters p;
  ASSERT_EQ(p.aggregation, Aggregation::SumTimesInverseCost);
  const std::vector<TypeScore> s{{0, 3.0, 4, 3.0}, {1, 2.0, 2, 3.0}};
  const double wm = 100, total = 9, u_max = 10;
  EXPECT_NEAR(rewardOf(s, 1, wm, total, u_max, p, nullptr, nullptr), 32.0 / 156, 1e-15);
  EXPECT_NEAR(rewardOf(s, 2, wm, total, u_max, p, nullptr, nullptr), (0.2 * 320 / 3) / 156, 1e-15);
  double utility = -1, recognition = -1, sum = -1;
  EXPECT_NEAR(rewardOf(s, 3, wm, total, u_max, p, &utility, &recognition, &sum),
              (0.5 * 310 / 3) / 156, 1e-15);
  EXPECT_NEAR(utility, 0.5, 1e-15);
  EXPECT_NEAR(recognition, 1.0 / 3, 1e-15);
  EXPECT_NEAR(sum, 5.0, 1e-15);
  for (ObjectSetSearch search : {ObjectSetSearch::PerType, ObjectSetSearch::PowerSet}) {
    p.object_set_search = search;
    const ObjectSetChoice c = chooseObjectSet(s, wm, total, u_max, p);
    EXPECT_EQ(c.types, (std::vector<int>{0, 1})) << toString(search);
    EXPECT_NEAR(c.reward, (0.5 * 310 / 3) / 156, 1e-15);
    EXPECT_NEAR(c.utility_sum, 5.0, 1e-15);
  }
  p.aggregation = Aggregation::MeanTimesInverseCost;
  const ObjectSetChoice mean = chooseObjectSet(s, wm, total, u_max, p);
  EXPECT_EQ(mean.types, std::vector<int>{1});
  EXPECT_NEAR(mean.reward, (1.0 * 320 / 3) / 156, 1e-14);
}

// The same types but the second adds little (U = 0.1) and the view is far (wm = 6): its
// recognition costs more than its utility brings, so the single type wins.
//   {0}:    0.3 * (6 + 20/3) / 156 = 3.8 / 156
//   {0, 1}: 0.31 * (6 + 10/3) / 156 = 2.893 / 156
TEST(ObjectSet, SumTimesInverseCostLeavesOutATypeThatAddsTooLittle) {
  NbvParameters p;
  const std::vector<TypeScore> s{{0, 3.0, 4, 3.0}, {1, 0.1, 1, 3.0}};
  for (ObjectSetSearch search : {ObjectSetSearch::PerType, ObjectSetSearch::PowerSet}) {
    p.object_set_search = search;
    const ObjectSetChoice c = chooseObjectSet(s, 6, 9, 10, p);
    EXPECT_EQ(c.types, std::vector<int>{0}) << toString(search);
    EXPECT_NEAR(c.reward, 3.8 / 156, 1e-15);
  }
  EXPECT_NEAR(rewardOf(s, 3, 6, 9, 10, p, nullptr, nullptr), 0.31 * (28.0 / 3) / 156, 1e-15);
}

TEST(ObjectSet, BothSearchesAgreeOnWholeProblems) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    RandomProblemSpec spec;
    spec.poses = 300;
    spec.objects = 5;
    NbvProblem pb = randomProblem(spec, seed);
    pb.params.hex_radius = 0.3;
    pb.params.max_iterations = 3;
    pb.params.object_set_search = ObjectSetSearch::PowerSet;
    const NbvResult full = estimateNbv(pb);
    pb.params.object_set_search = ObjectSetSearch::PerType;
    const NbvResult fast = estimateNbv(pb);
    ASSERT_TRUE(fast.found);
    EXPECT_EQ(full.best.types, fast.best.types) << "seed " << seed;
    EXPECT_EQ(full.best.reward, fast.best.reward) << "seed " << seed;
    EXPECT_TRUE(full.best.X_WP.isApprox(fast.best.X_WP, 0.0));
  }
}

}  // namespace
}  // namespace asr::nbv
