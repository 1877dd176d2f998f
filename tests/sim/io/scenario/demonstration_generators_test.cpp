#include "sim/io/scenario/demonstration_generators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace asr::sim {
namespace {

SlideSquare rule(int samples, double side = 0.3) {
  SlideSquare r;
  r.X_WO_centre = makePlanarPose(1.0, 2.0, 0.5, 0.7);
  r.side = side;
  r.samples = samples;
  return r;
}

TEST(SlideSquare, SerpentineOverTheGrid) {
  // 9 samples: k = 3, spacing 0.15, rows along +x alternating direction.
  const auto poses = slideSquare(rule(9));
  ASSERT_EQ(poses.size(), 9u);
  const double xs[9] = {0.85, 1.0, 1.15, 1.15, 1.0, 0.85, 0.85, 1.0, 1.15};
  const double ys[9] = {1.85, 1.85, 1.85, 2.0, 2.0, 2.0, 2.15, 2.15, 2.15};
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(poses[i].translation().x(), xs[i], 1e-12) << i;
    EXPECT_NEAR(poses[i].translation().y(), ys[i], 1e-12) << i;
    EXPECT_DOUBLE_EQ(poses[i].translation().z(), 0.7);
    EXPECT_TRUE(poses[i].rotation().isApprox(rule(9).X_WO_centre.rotation()));
  }
}

TEST(SlideSquare, FirstSamplesOfALargerGridStayInTheSquare) {
  const auto poses = slideSquare(rule(10, 0.1));  // k = 4
  ASSERT_EQ(poses.size(), 10u);
  std::set<std::pair<long, long>> distinct;
  for (const Pose3& X : poses) {
    EXPECT_LE(std::abs(X.translation().x() - 1.0), 0.05 + 1e-12);
    EXPECT_LE(std::abs(X.translation().y() - 2.0), 0.05 + 1e-12);
    distinct.insert(
        {std::lround(X.translation().x() * 1e6), std::lround(X.translation().y() * 1e6)});
  }
  EXPECT_EQ(distinct.size(), 10u);
  // Consecutive samples are grid neighbours: the object slides, it does not jump.
  for (std::size_t i = 1; i < poses.size(); ++i)
    EXPECT_NEAR((poses[i].translation() - poses[i - 1].translation()).norm(), 0.1 / 3, 1e-12);
}

TEST(SlideSquare, HeightsSplitTheSamplesIntoEqualBlocks) {
  SlideSquare r = rule(7);
  r.heights = {0.8, 1.2, 1.6};
  const auto poses = slideSquare(r);
  const double expected[7] = {0.8, 0.8, 0.8, 1.2, 1.2, 1.6, 1.6};  // heights[i * 3 / 7]
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(poses[i].translation().z(), expected[i]) << i;
}

TEST(SlideSquare, OneSampleIsTheCentre) {
  const auto poses = slideSquare(rule(1));
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_TRUE(poses[0].isApprox(rule(1).X_WO_centre));
}

TEST(SlideSquare, PhaseStartsFurtherAlongTheSerpentine) {
  SlideSquare r = rule(9);
  r.heights = {0.5, 0.9};
  const std::vector<Pose3> plain = slideSquare(rule(9));
  r.phase = 3;
  const std::vector<Pose3> shifted = slideSquare(r);
  ASSERT_EQ(shifted.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_TRUE(
        shifted[i].translation().head<2>().isApprox(plain[(i + 3) % 9].translation().head<2>()))
        << i;
    EXPECT_DOUBLE_EQ(shifted[i].translation().z(), i * 2 < 9 ? 0.5 : 0.9);  // heights follow i
  }
  r.phase = 9;
  EXPECT_THROW(slideSquare(r), std::invalid_argument);
  r.phase = -1;
  EXPECT_THROW(slideSquare(r), std::invalid_argument);
}

TEST(SlideSquare, RejectsBadRules) {
  EXPECT_THROW(slideSquare(rule(0)), std::invalid_argument);
  EXPECT_THROW(slideSquare(rule(4, 0.0)), std::invalid_argument);
  SlideSquare r = rule(2);
  r.heights = {1, 2, 3};
  EXPECT_THROW(slideSquare(r), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
