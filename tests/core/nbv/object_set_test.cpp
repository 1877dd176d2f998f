// The power-set search and the exact per-type shortcut choose the same object set with the same
// reward (reference 1.10), on random scores and on whole random problems.
#include <random>

#include <gtest/gtest.h>

#include "core/nbv/nbv_estimator.h"
#include "core/nbv/object_set.h"
#include "core/nbv/random_problem.h"

namespace asr::nbv {
namespace {

TEST(ObjectSet, PerTypeEqualsPowerSetOnRandomScores) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 5.0), run(1.0, 6.0), move(0.0, 156.0);
  for (Aggregation a : {Aggregation::WeightedSum, Aggregation::MeanTimesInverseCost}) {
    for (int trial = 0; trial < 2000; ++trial) {
      std::vector<TypeScore> scores;
      const int n = 1 + static_cast<int>(rng() % 8);
      double total = 0, u_all = 0;
      for (int t = 0; t < n; ++t) {
        scores.push_back(TypeScore{t, u(rng), 1 + static_cast<int>(rng() % 20), run(rng)});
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
      ASSERT_EQ(full.types, fast.types) << "trial " << trial;
      ASSERT_EQ(full.reward, fast.reward);
      if (a == Aggregation::MeanTimesInverseCost) {
        ASSERT_EQ(fast.types.size(), 1u);
      }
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
