// The movement terms of the inverse cost (paper Algo. 3 lines 2-4) under both `cost_terms`, by
// hand. Defaults but sigma 2 m (set below): pan span 40 deg, tilt span 70 deg, w_B 135, w_pan =
// w_tilt 1, w_R 10.
#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/nbv/inverse_cost.h"

namespace asr::nbv {
namespace {

NbvParameters withTerms(CostTerms terms) {
  NbvParameters p;
  p.cost_terms = terms;
  p.sigma_base = 2;  // the hand values below
  return p;
}

// Driving 2 m straight back (-x) with the heading kept, pan 0 -> 10 deg, tilt 0 -> -35 deg.
//   c_b   = exp(-2^2 / (2 * 2^2)) = exp(-0.5) = 0.60653
//   pan   = 1 - 10/40 = 0.75, tilt = 1 - 35/70 = 0.5
// Original: the driving direction is pi, so the robot turns pi there and pi back:
//   c_r = 1 - (pi + pi) / 2pi = 0; ptu = the slower axis, tilt 0.5 (1 * 0.5 < 1 * 0.75);
//   weighted movement = 135 * 0.60653 + 1 * 0.5 + 10 * 0 = 82.38.
// Paper: the heading does not change, c_r = 1 - 0 / 2pi = 1; i_p = 1 * 0.75 + 1 * 0.5 = 1.25;
//   weighted movement = 135 * 0.60653 + 1.25 + 10 * 1 = 93.13.
TEST(InverseCost, DrivingStraightBackUnderBothTerms) {
  const RobotConfiguration from{0, 0, 0, 0, 0};
  const RobotConfiguration to{-2, 0, 0, degToRad(10), degToRad(-35)};
  const double c_b = std::exp(-0.5);

  const InverseCosts o = movementInverseCosts(from, to, withTerms(CostTerms::Original));
  EXPECT_NEAR(o.base_distance, c_b, 1e-15);
  EXPECT_NEAR(o.base_rotation, 0.0, 1e-15);
  EXPECT_NEAR(o.pan, 0.75, 1e-12);
  EXPECT_NEAR(o.tilt, 0.5, 1e-12);
  EXPECT_EQ(o.ptu_axis, PtuAxis::Tilt);
  EXPECT_NEAR(o.ptu, 0.5, 1e-12);
  EXPECT_NEAR(o.weighted_movement, 135 * c_b + 0.5, 1e-12);

  const InverseCosts q = movementInverseCosts(from, to, withTerms(CostTerms::Paper));
  EXPECT_NEAR(q.base_distance, c_b, 1e-15);
  EXPECT_NEAR(q.base_rotation, 1.0, 1e-15);
  EXPECT_NEAR(q.pan, 0.75, 1e-12);
  EXPECT_NEAR(q.tilt, 0.5, 1e-12);
  EXPECT_EQ(q.ptu_axis, PtuAxis::Both);
  EXPECT_NEAR(q.ptu, 1.25 / 2, 1e-12);
  EXPECT_NEAR(q.weighted_movement, 135 * c_b + 1.25 + 10, 1e-12);
}

// Driving diagonally to (1, 1) with the heading 0 kept: the driving direction is 45 deg.
// Original: 1 - (pi/4 + pi/4) / 2pi = 0.75. Paper: 1 - 0 = 1.
// A pure turn from 170 to -170 deg is 20 deg the short way under both: 1 - 20/360.
TEST(InverseCost, RotationTermsByHand) {
  const RobotConfiguration from{0, 0, 0, 0, 0};
  const RobotConfiguration diagonal{1, 1, 0, 0, 0};
  EXPECT_NEAR(movementInverseCosts(from, diagonal, withTerms(CostTerms::Original)).base_rotation,
              0.75, 1e-15);
  EXPECT_NEAR(movementInverseCosts(from, diagonal, withTerms(CostTerms::Paper)).base_rotation, 1.0,
              1e-15);
  const RobotConfiguration a{0, 0, degToRad(170), 0, 0}, b{0, 0, degToRad(-170), 0, 0};
  for (CostTerms t : {CostTerms::Original, CostTerms::Paper})
    EXPECT_NEAR(movementInverseCosts(a, b, withTerms(t)).base_rotation, 1.0 - 20.0 / 360.0, 1e-12)
        << toString(t);
}

// The normaliser of the product rewards is the largest inverse cost: 135 + 1 + 10 + 10 = 156
// with the original's one PTU axis, 135 + 1 + 1 + 10 + 10 = 157 with the paper's two; standing
// still costs nothing, so the movement part then reaches it minus w_Rec.
TEST(InverseCost, NormalisersCountThePtuAxesTheTermsUse) {
  const RobotConfiguration here{1, 2, 0.3, 0.1, -0.2};
  for (CostTerms t : {CostTerms::Original, CostTerms::Paper}) {
    const NbvParameters p = withTerms(t);
    const double n = t == CostTerms::Original ? 156 : 157;
    EXPECT_DOUBLE_EQ(inverseCostNormalization(p), n) << toString(t);
    EXPECT_DOUBLE_EQ(ratingNormalization(p), n + 60) << toString(t);
    EXPECT_NEAR(movementInverseCosts(here, here, p).weighted_movement, n - 10, 1e-12)
        << toString(t);
  }
  EXPECT_EQ(parseCostTerms("paper"), CostTerms::Paper);
  EXPECT_THROW(parseCostTerms("fastest"), std::invalid_argument);
}

}  // namespace
}  // namespace asr::nbv
