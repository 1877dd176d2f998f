#include "core/ism/voting_space.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace asr::ism {
namespace {

constexpr double kB = 0.1;

TEST(VotingSpaceTest, BinsAreCentredOnMultiplesOfTheEdge) {
  EXPECT_EQ(discretizeToBin(0.0, kB), 0);
  EXPECT_EQ(discretizeToBin(0.049, kB), 0);
  EXPECT_EQ(discretizeToBin(0.051, kB), 1);
  EXPECT_EQ(discretizeToBin(-0.051, kB), -1);
  EXPECT_EQ(discretizeToBin(-0.049, kB), 0);
  // the 1e-6 snap puts a quotient just below a boundary into the upper bin
  EXPECT_EQ(discretizeToBin(0.05 - 1e-9, kB), 1);
  EXPECT_EQ(discretizeToBin(0.05 - 1e-6, kB), 0);
  EXPECT_EQ(discretizeToBin(-0.05 - 1e-9, kB), 0);
  EXPECT_EQ(discretizeToBin(-0.05 - 1e-6, kB), -1);
  // half-way between two boundaries nothing snaps
  EXPECT_EQ(discretizeToBin(0.1, kB), 1);
  EXPECT_EQ(discretizeToBin(-0.1, kB), -1);
}

TEST(VotingSpaceTest, MatchesFloorWithTheSnapAndRejectsIndicesOffTheGrid) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-5000.0, 5000.0);
  for (int i = 0; i < 100000; ++i) {
    const double v = x(rng);
    const double q = (v + 0.5 * kB) / kB;
    const double nearest = std::round(q);
    const int expected = static_cast<int>(std::abs(q - nearest) < 1e-6 ? nearest : std::floor(q));
    ASSERT_EQ(discretizeToBin(v, kB), expected) << v;
  }
  EXPECT_THROW(discretizeToBin(std::nan(""), kB), std::out_of_range);
  EXPECT_THROW(discretizeToBin(1e6, kB), std::out_of_range);
  EXPECT_THROW(discretizeToBin(-1e6, kB), std::out_of_range);
}

TEST(VotingSpaceTest, GroupsItemsPerBinInItemOrder) {
  VotingSpace space(kB);
  space.assign({Eigen::Vector3d(0.31, 0, 0), Eigen::Vector3d(0.01, 0.02, 0),
                Eigen::Vector3d(0.29, 0.01, 0.04)});
  ASSERT_EQ(space.bins().size(), 2u);
  EXPECT_EQ(space.bins()[0].coords, Eigen::Vector3i(0, 0, 0));
  EXPECT_EQ(space.bins()[1].coords, Eigen::Vector3i(3, 0, 0));
  EXPECT_EQ(space.items(), (std::vector<int>{1, 0, 2}));
  EXPECT_EQ(space.bins()[1].begin, 1);
  EXPECT_EQ(space.bins()[1].end, 3);
  EXPECT_EQ(space.column(Eigen::Vector3i(0, 0, 0)), std::make_pair(0, 1));
  EXPECT_EQ(space.column(Eigen::Vector3i(3, 0, 0)), std::make_pair(1, 2));
  // a column holds the bins at z - 1 .. z + 1
  EXPECT_EQ(space.column(Eigen::Vector3i(3, 0, 1)), std::make_pair(1, 2));
  EXPECT_EQ(space.column(Eigen::Vector3i(3, 0, -1)), std::make_pair(1, 2));
  for (const Eigen::Vector3i& c : {Eigen::Vector3i(3, 0, 2), Eigen::Vector3i(1, 0, 0),
                                   Eigen::Vector3i(3, 1, 0), Eigen::Vector3i(9, 9, 9)}) {
    const auto [first, last] = space.column(c);
    EXPECT_EQ(first, last);
  }
  // assign replaces the items
  space.assign({Eigen::Vector3d(-0.3, 0, 0)});
  ASSERT_EQ(space.bins().size(), 1u);
  EXPECT_EQ(space.bins()[0].coords, Eigen::Vector3i(-3, 0, 0));
}

// The bins and their items are those of a plain stable sort by (x, y, z), also for a spread of
// bins that needs several radix passes.
TEST(VotingSpaceTest, OrderEqualsAStableLexicographicSort) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> wide(-40.0, 40.0);
  std::uniform_int_distribution<int> pick(0, 19);
  std::vector<Eigen::Vector3d> centres;
  for (int i = 0; i < 20; ++i) centres.emplace_back(wide(rng), wide(rng), wide(rng) * 0.1);
  std::normal_distribution<double> jitter(0.0, 0.15);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 3000; ++i) {
    p.push_back(centres[pick(rng)] + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)));
  }
  VotingSpace space(kB);
  space.assign(p);

  std::vector<int> expected(p.size());
  for (int i = 0; i < static_cast<int>(p.size()); ++i) expected[i] = i;
  const auto coords = [&](int i) {
    return std::vector<int>{discretizeToBin(p[i].x(), kB), discretizeToBin(p[i].y(), kB),
                            discretizeToBin(p[i].z(), kB)};
  };
  std::stable_sort(expected.begin(), expected.end(),
                   [&](int a, int b) { return coords(a) < coords(b); });
  EXPECT_EQ(space.items(), expected);
  for (std::size_t k = 0; k < space.bins().size(); ++k) {
    const VotingSpace::Bin& bin = space.bins()[k];
    ASSERT_LT(bin.begin, bin.end);
    for (int i = bin.begin; i < bin.end; ++i) {
      const std::vector<int> c = coords(space.items()[i]);
      EXPECT_EQ(Eigen::Vector3i(c[0], c[1], c[2]), bin.coords);
    }
    if (k > 0) {
      EXPECT_EQ(space.bins()[k - 1].end, bin.begin);
    }
    // the column through a bin starts at the bin below it or at the bin itself
    const auto [first, last] = space.column(bin.coords);
    EXPECT_LE(first, static_cast<int>(k));
    EXPECT_GT(last, static_cast<int>(k));
  }
}

TEST(VotingSpaceTest, RejectsPositionsOutsideTheGrid) {
  VotingSpace space(kB);
  EXPECT_THROW(space.assign({Eigen::Vector3d(2e5, 0, 0)}), std::out_of_range);
  EXPECT_THROW(space.assign({Eigen::Vector3d(0, std::nan(""), 0)}), std::out_of_range);
  EXPECT_THROW(VotingSpace(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace asr::ism
