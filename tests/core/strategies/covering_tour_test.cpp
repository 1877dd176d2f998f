// The oracle's planner (core/strategies/covering_tour.h) against brute force: on small random
// problems the exact plan costs exactly what the cheapest of all sequences of looks costs, and
// the greedy plan covers everything at no less than that.
#include "core/strategies/covering_tour.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>

#include "core/common/random.h"

namespace asr {
namespace {

// Points in a 6 m square; travel is the distance at 0.5 m/s.
CoverProblem randomProblem(std::mt19937_64& rng, int items, int views, int groups) {
  CoverProblem p;
  p.items = items;
  std::vector<Eigen::Vector2d> at{Eigen::Vector2d::Zero()};
  for (int v = 0; v < views; ++v) {
    at.emplace_back(uniform(rng, 0.0, 6.0), uniform(rng, 0.0, 6.0));
    std::uint32_t c = 0;
    while (c == 0)
      for (int i = 0; i < items; ++i)
        if (bernoulli(rng, 0.35)) c |= 1u << i;
    p.covers.push_back(c);
  }
  p.travel.resize(views + 1, views + 1);
  for (int a = 0; a <= views; ++a)
    for (int b = 0; b <= views; ++b) p.travel(a, b) = (at[a] - at[b]).norm() / 0.5;
  for (int i = 0; i < items; ++i) p.item_group.push_back(uniformInt(rng, 0, groups - 1));
  for (int g = 0; g < groups; ++g) p.group_cost.push_back(uniform(rng, 1.0, 5.0));
  p.look_cost = 2.0;
  return p;
}

std::uint32_t groupsOf(const CoverProblem& p, std::uint32_t items) {
  std::uint32_t g = 0;
  for (int i = 0; i < p.items; ++i)
    if (items >> i & 1u) g |= 1u << p.item_group[i];
  return g;
}

// Every sequence of looks (a view and a non-empty set of the detectors of its new items) that
// detects something new at each step, searched depth first: the cheapest that detects `target`.
double bruteForce(const CoverProblem& p, std::uint32_t target, std::uint32_t mask, int at,
                  double cost) {
  if (mask == target) return cost;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < static_cast<int>(p.covers.size()); ++j) {
    const std::uint32_t fresh = p.covers[j] & target & ~mask;
    const std::uint32_t present = groupsOf(p, fresh);
    for (std::uint32_t g = present; g != 0; g = (g - 1) & present) {
      std::uint32_t got = 0;
      double look = p.look_cost;
      for (int i = 0; i < p.items; ++i)
        if ((fresh >> i & 1u) && (g >> p.item_group[i] & 1u)) got |= 1u << i;
      for (std::size_t k = 0; k < p.group_cost.size(); ++k)
        if (g >> k & 1u) look += p.group_cost[k];
      best = std::min(best,
                      bruteForce(p, target, mask | got, j + 1, cost + p.travel(at, j + 1) + look));
    }
  }
  return best;
}

std::uint32_t coverable(const CoverProblem& p) {
  std::uint32_t t = 0;
  for (const std::uint32_t c : p.covers) t |= c;
  return t;
}

std::uint32_t detected(const CoveringTour& tour) {
  std::uint32_t m = 0;
  for (const PlannedLook& l : tour.looks) m |= l.items;
  return m;
}

TEST(CoveringTour, ExactPlanIsTheCheapestOfEverySequenceOfLooks) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const int items = uniformInt(rng, 1, 4), views = uniformInt(rng, 1, 5);
    const CoverProblem p = randomProblem(rng, items, views, uniformInt(rng, 1, 3));
    const CoveringTour tour = planCoveringTour(p);
    ASSERT_TRUE(tour.exact);
    const std::uint32_t target = coverable(p);
    EXPECT_EQ(tour.covered, target);
    EXPECT_EQ(detected(tour), target) << "trial " << trial;
    EXPECT_NEAR(tour.cost, bruteForce(p, target, 0, 0, 0.0), 1e-9) << "trial " << trial;
    EXPECT_NEAR(planCost(p, tour.looks), tour.cost, 1e-9);
  }
}

TEST(CoveringTour, GreedyPlanCoversEverythingAndCostsNoLessThanTheExactOne) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const CoverProblem p = randomProblem(rng, uniformInt(rng, 2, 6), uniformInt(rng, 2, 8), 2);
    const CoveringTour exact = planCoveringTour(p);
    const CoveringTour greedy = planCoveringTour(p, 0.0);  // no budget: greedy
    ASSERT_TRUE(exact.exact);
    ASSERT_FALSE(greedy.exact);
    EXPECT_EQ(detected(greedy), coverable(p));
    EXPECT_GE(greedy.cost, exact.cost - 1e-9);
    EXPECT_NEAR(planCost(p, greedy.looks), greedy.cost, 1e-9);
  }
}

// Running fewer detectors at a look can be cheaper: item 0 (type A) and item 1 (type B) are seen
// from view 0, item 2 (type A) only from view 1 beside it, where A runs anyway; so view 0 runs B
// alone and view 1 runs A for items 0 and 2.
TEST(CoveringTour, RunsADetectorWhereItIsNeededAnyway) {
  CoverProblem p;
  p.items = 3;
  p.covers = {0b011, 0b101};
  p.travel = Eigen::MatrixXd::Constant(3, 3, 1.0);
  p.travel.diagonal().setZero();
  p.travel(0, 2) = p.travel(2, 0) = 3.0;  // view 0 is nearer the start
  p.item_group = {0, 1, 0};
  p.group_cost = {10.0, 1.0};
  p.look_cost = 2.0;
  const CoveringTour tour = planCoveringTour(p);
  ASSERT_EQ(tour.looks.size(), 2u);
  EXPECT_EQ(tour.looks[0].view, 0);
  EXPECT_EQ(tour.looks[0].groups, 0b10u);
  EXPECT_EQ(tour.looks[1].items, 0b101u);
  EXPECT_DOUBLE_EQ(tour.cost, 1 + 2 + 1 + 1 + 2 + 10);  // both at view 0 would cost 28
}

TEST(CoveringTour, ItemsNoViewSeesAreLeftOutAndBadProblemsThrow) {
  CoverProblem p;
  p.items = 2;
  p.covers = {0b01};
  p.travel = Eigen::MatrixXd::Zero(2, 2);
  p.item_group = {0, 0};
  p.group_cost = {1.0};
  const CoveringTour tour = planCoveringTour(p);
  EXPECT_EQ(tour.covered, 0b01u);
  ASSERT_EQ(tour.looks.size(), 1u);
  p.travel = Eigen::MatrixXd::Zero(3, 3);  // the wrong size
  EXPECT_THROW(planCoveringTour(p), std::invalid_argument);
  p.travel = Eigen::MatrixXd::Zero(2, 2);
  p.item_group = {0, 1};  // group 1 has no cost
  EXPECT_THROW(planCoveringTour(p), std::invalid_argument);
  p.items = kMaxCoverItems + 1;
  EXPECT_THROW(planCoveringTour(p), std::invalid_argument);
}

}  // namespace
}  // namespace asr
