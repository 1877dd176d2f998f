// Open tours by nearest neighbour and 2-opt (core/strategies/tour.h).
#include "core/strategies/tour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/common/random.h"

namespace asr {
namespace {

Eigen::MatrixXd distances(const std::vector<Eigen::Vector2d>& points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b) d(a, b) = (points[a] - points[b]).norm();
  return d;
}

TEST(Tour, VisitsStopsOnALineInOrder) {
  const Eigen::MatrixXd d = distances({{0, 0}, {3, 0}, {1, 0}, {2, 0}});
  EXPECT_EQ(shortTour(d), (std::vector<int>{2, 3, 1}));
  EXPECT_DOUBLE_EQ(tourCost(d, {2, 3, 1}), 3.0);
}

// 2-opt undoes the detour nearest neighbour takes here: from the start the nearest stop leads
// away from the others, and every stop is visited once.
TEST(Tour, TwoOptIsNeverWorseThanNearestNeighbourAndNearTheOptimum) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Eigen::Vector2d> p;
    for (int i = 0; i < 7; ++i) p.emplace_back(uniform(rng, 0.0, 5.0), uniform(rng, 0.0, 5.0));
    const Eigen::MatrixXd d = distances(p);
    const std::vector<int> improved = shortTour(d);
    const std::vector<int> greedy = shortTour(d, 0);  // no 2-opt pass
    std::vector<int> sorted = improved;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, (std::vector<int>{1, 2, 3, 4, 5, 6}));
    EXPECT_LE(tourCost(d, improved), tourCost(d, greedy) + 1e-12);
    std::vector<int> order{1, 2, 3, 4, 5, 6};
    double best = tourCost(d, order);
    while (std::next_permutation(order.begin(), order.end()))
      best = std::min(best, tourCost(d, order));
    EXPECT_LE(tourCost(d, improved), 1.25 * best) << "trial " << trial;
  }
}

}  // namespace
}  // namespace asr
