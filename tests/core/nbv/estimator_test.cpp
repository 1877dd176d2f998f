// Algorithm 1 end to end: the fast position rater agrees with the plain formulas, a toy problem
// with a known optimum is solved, results are bit-for-bit reproducible, the hierarchical
// search stays close to the exhaustive reference, positions are pruned as Algo. 2 line 2 says
// and the position threshold ends the search.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"
#include "core/nbv/candidate_sampling.h"
#include "core/nbv/nbv_estimator.h"
#include "core/nbv/position_rater.h"
#include "core/nbv/random_problem.h"
#include "core/robot/inverse_kinematics.h"

namespace asr::nbv {
namespace {

NbvProblem smallProblem(std::uint64_t seed) {
  RandomProblemSpec spec;
  spec.poses = 400;
  NbvProblem pb = randomProblem(spec, seed);
  pb.params.hex_radius = 0.3;
  return pb;
}

TEST(PositionRater, AgreesWithThePlainFormulas) {
  for (Aggregation a : {Aggregation::WeightedSum, Aggregation::MeanTimesInverseCost,
                        Aggregation::SumTimesInverseCost}) {
    NbvProblem pb = smallProblem(3);
    pb.params.aggregation = a;
    const ViewIndex index(pb.params);
    const auto& orientations = index.orientations();
    PositionRater rater(pb.poses, {}, index, pb.params);
    PositionRating out;
    int compared = 0;
    const Eigen::Vector3d c = pb.poses.poses()[0].X_WB.translation();
    for (double dx = -1.5; dx <= 1.5; dx += 0.5)
      for (double dy = -1.5; dy <= 1.5; dy += 0.5) {
        const Eigen::Vector2d xy(c.x() + dx, c.y() + dy);
        rater.rate(xy, out);
        std::vector<double> fast(orientations.size(), 0.0);
        for (std::size_t i = 0; i < out.orientations.size(); ++i)
          for (int k = out.offsets[i]; k < out.offsets[i + 1]; ++k)
            fast[out.orientations[i]] += out.scores[k].utility_sum;
        for (std::size_t q = 0; q < orientations.size(); ++q) {
          const Pose3 X = reachablePivotPose(pb.params.mount, xy.x(), xy.y(),
                                             orientations[q].azimuth, orientations[q].tilt);
          // With w_Rec = 0 every type with utility is chosen, so the view's utility is the
          // total over all types.
          NbvProblem all = pb;
          all.params.omega_recognition = 0;
          all.params.aggregation = Aggregation::WeightedSum;
          const double plain = rateView(all, X, 1.0).utility;
          ASSERT_NEAR(fast[q], plain, 1e-9) << "q " << q;
          compared += plain > 0;
        }
      }
    EXPECT_GT(compared, 10);
  }
}

// Twelve poses on a ring of radius 0.25 m around a pillar, each seen only from straight
// outside (one radial line of sight), at the camera height of tilt 0. The best view looks at
// the pillar horizontally from the robot's side, with a ring pose at the ideal depth 0.95 m.
TEST(Estimator, RingAroundAPillar) {
  NbvProblem pb;
  pb.map = OccupancyGrid({0, 0}, 0.05, 200, 200, CellState::Free);
  pb.map.fillBox({4.8, 4.8}, {5.2, 5.2}, CellState::Occupied);
  const int ring = pb.poses.addType({"ring", {{1, 0, 0}}, 3.0});
  const double z = pivotHeight(pb.params.mount, 0.0);
  for (int i = 0; i < 12; ++i) {
    const double a = kTwoPi * i / 12;
    pb.poses.addPose(ring, "r",
                     makePlanarPose(5 + 0.25 * std::cos(a), 5 + 0.25 * std::sin(a), a, z));
  }
  pb.current = RobotConfiguration{5, 2.5, kPi / 2, 0, 0};  // south of the pillar, facing it
  const NbvResult r = estimateNbv(pb);
  ASSERT_TRUE(r.found);
  const Eigen::Vector3d p = r.best.X_WP.translation();
  const Eigen::Vector3d v = viewDirection(r.best.X_WP);
  // On the robot's side, looking at the pillar axis, level.
  EXPECT_LT(p.y(), 5.0);
  const Eigen::Vector2d to_axis = (Eigen::Vector2d(5, 5) - p.head<2>()).normalized();
  EXPECT_GT(v.head<2>().normalized().dot(to_axis), std::cos(degToRad(6)));
  EXPECT_LT(std::abs(tiltOf(v)), degToRad(6));
  // A ring pose sits near the middle of the depth range, seen along its line of sight.
  const double depth = (Eigen::Vector2d(5, 5) - p.head<2>()).norm() - 0.25;
  EXPECT_NEAR(depth, 0.95, 0.15);
  EXPECT_EQ(r.best.types, std::vector<int>{ring});
  // ... well: the view's utility sum (the weighted sum's U) is above 0.7 (the mean, which also
  // divides by the other culled ring poses, pulled its view a little off the ideal: 0.74).
  NbvProblem sum = pb;
  sum.params.aggregation = Aggregation::WeightedSum;
  EXPECT_GT(rateView(sum, r.best.X_WP, 0).utility, 0.7);
  // The configuration realises the view.
  const auto X = cameraPoses(pb.params.mount, r.best.configuration).X_WP;
  EXPECT_TRUE(X.isApprox(r.best.X_WP, 1e-9));
  // Every step is recorded; the stop rule ended it before the limit.
  EXPECT_GE(r.steps.size(), 2u);
  EXPECT_LT(static_cast<int>(r.steps.size()), pb.params.max_iterations);
}

TEST(Estimator, BitForBitDeterministic) {
  const NbvProblem pb = smallProblem(11);
  const NbvResult a = estimateNbv(pb), b = estimateNbv(pb);
  ASSERT_TRUE(a.found);
  EXPECT_EQ(std::memcmp(a.best.X_WP.data(), b.best.X_WP.data(), sizeof(double) * 16), 0);
  EXPECT_EQ(std::memcmp(&a.best.reward, &b.best.reward, sizeof(double)), 0);
  EXPECT_EQ(a.candidates_rated, b.candidates_rated);
  EXPECT_EQ(a.steps.size(), b.steps.size());
}

// The quality target is a median over problems: the coarse 0.5 m start can settle in a
// lesser basin on single problems (74% on seed 4), so the median and a floor are checked. The
// target of 95% is checked on 50 C2-like problems by BM_NbvQuality (docs/benchmarks.md); on
// these 7 small ones (with refine_other_set) the default sum form reaches 1.00 in the median
// (min 0.89), the mean 1.00 (min 0.94), the weighted sum 0.99 (min 0.77).
TEST(Estimator, CloseToTheExhaustiveOptimum) {
  struct Floor {
    Aggregation aggregation;
    double median, min;
  };
  for (const Floor& floor : {Floor{Aggregation::WeightedSum, 0.95, 0.7},
                             Floor{Aggregation::MeanTimesInverseCost, 0.9, 0.5},
                             Floor{Aggregation::SumTimesInverseCost, 0.95, 0.7}}) {
    std::vector<double> ratios;
    for (std::uint64_t seed = 1; seed <= 7; ++seed) {
      NbvProblem pb = smallProblem(seed);
      pb.params.aggregation = floor.aggregation;
      const NbvResult h = estimateNbv(pb);
      ASSERT_TRUE(h.found);
      const NbvResult e = exhaustiveNbv(pb, h.steps.back().hex_radius);
      ASSERT_TRUE(e.found);
      // Compare both views under the exhaustive run's normaliser.
      const double u_max = e.steps.back().u_max;
      const double hierarchical = rateView(pb, h.best.X_WP, u_max).reward;
      const double optimum = rateView(pb, e.best.X_WP, u_max).reward;
      EXPECT_NEAR(optimum, e.best.reward, 1e-9);
      ratios.push_back(hierarchical / optimum);
    }

    std::sort(ratios.begin(), ratios.end());
    EXPECT_GE(ratios[ratios.size() / 2], floor.median) << toString(floor.aggregation);
    EXPECT_GT(ratios.front(), floor.min) << toString(floor.aggregation);
  }
}

// A view rated against a smaller U_max than its own utility (an aimed view against the last
// step's U_max, core/asr/view_aiming.h) is normalised by its own U(V, all types), so the sum
// forms keep U / U_max <= 1 and r <= 1 (docs/nbv.md). Before, such views reached r = 1.012.
TEST(Estimator, RateViewKeepsUtilityAndRewardAtMostOne) {
  for (Aggregation a : {Aggregation::WeightedSum, Aggregation::SumTimesInverseCost}) {
    NbvProblem pb = smallProblem(3);
    pb.params.aggregation = a;
    pb.params.omega_recognition = 0;  // every type with utility is taken
    const NbvResult h = estimateNbv(pb);
    ASSERT_TRUE(h.found);
    const RatedView own = rateView(pb, h.best.X_WP, 0);
    const RatedView tiny = rateView(pb, h.best.X_WP, 1e-3 * own.utility_sum);
    EXPECT_EQ(tiny.reward, own.reward) << toString(a);
    if (a == Aggregation::SumTimesInverseCost) {
      EXPECT_NEAR(tiny.utility, 1.0, 1e-15);
    }
    EXPECT_LE(tiny.reward, 1.0) << toString(a);
  }
}

TEST(Estimator, NothingToSeeIsNotFound) {
  NbvProblem pb = smallProblem(2);
  for (std::size_t i = 0; i < pb.poses.size(); ++i)
    for (std::size_t k = 0; k < pb.poses.poses()[i].active.size(); ++k)
      pb.poses.setActive(i, k, false);
  const NbvResult r = estimateNbv(pb);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.steps.size(), 1u);
}

TEST(Estimator, UpdateSetMovesTheNextView) {
  NbvProblem pb = smallProblem(8);
  const NbvResult first = estimateNbv(pb);
  ASSERT_TRUE(first.found);
  pb.poses.updateSet(first.best.X_WP, first.best.types, pb.params);
  const NbvResult second = estimateNbv(pb);
  ASSERT_TRUE(second.found);
  EXPECT_FALSE(second.best.X_WP.isApprox(first.best.X_WP, 1e-6));
}

// The Doubling rule (default): radius start_spacing / 2^k, never below min_spacing, with the
// step whose radius reaches min_spacing the last one; each later step lies in a box of side
// box_radii * r_k around the previous best.
TEST(Estimator, DoublingRuleHalvesRadiusAndExtent) {
  NbvProblem pb = smallProblem(4);
  const NbvResult r = estimateNbv(pb);  // position_threshold 0: runs to min_spacing
  ASSERT_TRUE(r.found);
  const auto& p = pb.params;
  ASSERT_EQ(r.steps.size(), 4u);  // 0.5, 0.25, 0.125, 0.0625 m
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const double radius = p.start_spacing / std::pow(2.0, k);
    EXPECT_DOUBLE_EQ(r.steps[k].hex_radius, radius);
    if (k == 0) continue;
    const Eigen::Vector2d centre = r.steps[k - 1].best.X_WP.translation().head<2>();
    const double half = 0.5 * p.box_radii * radius;
    for (const auto& xy : r.steps[k].positions)
      EXPECT_TRUE(((xy - centre).cwiseAbs().array() <= half + 1e-12).all()) << "step " << k;
  }
  // halved_extent: the box of side (map size) / 2^k.
  pb.params.box_rule = BoxRule::HalvedExtent;
  const NbvResult m = estimateNbv(pb);
  for (std::size_t k = 1; k < m.steps.size(); ++k) {
    const Eigen::Vector2d centre = m.steps[k - 1].best.X_WP.translation().head<2>();
    const Eigen::Vector2d half = 0.5 * std::pow(0.5, k) * pb.map.size();
    for (const auto& xy : m.steps[k].positions)
      EXPECT_TRUE(((xy - centre).cwiseAbs().array() <= half.array() + 1e-12).all()) << "step " << k;
  }
  EXPECT_GT(m.candidates_rated, r.candidates_rated);
  // Far fewer candidates than the exhaustive lattice at the final radius.
  const NbvResult e = exhaustiveNbv(pb, r.steps.back().hex_radius);
  EXPECT_LT(r.candidates_rated * 20, e.candidates_rated);
}

// Algo. 2 line 2 (pruneIsolatedAndOccupiedPositions): a lattice position is rated exactly when
// its cell in the map inflated by robot_radius is Free and a searchable pose lies within the
// rater's reach of the position's reference point.
TEST(Estimator, PrunesOccupiedAndIsolatedPositions) {
  NbvProblem pb = smallProblem(9);
  // A box among the poses, so that inflation drops positions that could see something.
  const Eigen::Vector2d at = pb.poses.poses()[0].X_WB.translation().head<2>();
  pb.map.fillBox(at - Eigen::Vector2d(0.3, 0.3), at + Eigen::Vector2d(0.3, 0.3),
                 CellState::Occupied);
  // Poses with every line retired are not searchable: they keep no position alive.
  for (std::size_t i = 0; i < pb.poses.size(); ++i)
    if (pb.poses.poses()[i].type == 0)
      for (std::size_t k = 0; k < pb.poses.poses()[i].active.size(); ++k)
        pb.poses.setActive(i, k, false);
  const NbvResult r = estimateNbv(pb);
  ASSERT_TRUE(r.found);
  const OccupancyGrid inflated = pb.map.inflated(pb.params.robot_radius);
  const ViewIndex index(pb.params);
  const double reach = index.reach(), z_ref = index.referenceHeight();
  const auto searchableWithinReach = [&](const Eigen::Vector2d& xy) {
    for (const auto& pose : pb.poses.poses()) {
      if (!pose.lines_W.empty() && pose.activeCount() == 0) continue;
      const Eigen::Vector3d x = pose.X_WB.translation();
      const Eigen::Vector3d d(x.x() - xy.x(), x.y() - xy.y(), x.z() - z_ref);
      if (d.squaredNorm() <= reach * reach) return true;
    }
    return false;
  };
  // Step 0: the lattice over the whole map, aligned to the current pivot.
  std::vector<Eigen::Vector2d> lattice, expected;
  hexGridInBox(cameraPoses(pb.params.mount, pb.current).X_WP.translation().head<2>(),
               pb.params.start_spacing, pb.map.origin(), pb.map.origin() + pb.map.size(), lattice);
  int by_inflation = 0, by_reach = 0, occupied_near = 0;
  for (const auto& xy : lattice) {
    const bool free = inflated.stateAt(xy) == CellState::Free, near = searchableWithinReach(xy);
    if (free && near) expected.push_back(xy);
    if (!free && near) ++occupied_near;
    if (!free && near && pb.map.stateAt(xy) == CellState::Free) ++by_inflation;
    if (free && !near) ++by_reach;
  }
  EXPECT_EQ(r.steps[0].positions, expected);
  EXPECT_GT(occupied_near, 0);
  EXPECT_GT(by_inflation, 0);  // free in the raw map, within the robot radius of an obstacle
  EXPECT_GT(by_reach, 0);      // free, but no searchable pose within reach
  // Every later step's positions pass the same tests.
  for (std::size_t k = 0; k < r.steps.size(); ++k)
    for (const auto& xy : r.steps[k].positions) {
      EXPECT_EQ(inflated.stateAt(xy), CellState::Free) << "step " << k;
      EXPECT_TRUE(searchableWithinReach(xy)) << "step " << k;
    }
}

// The position_change rule (Algo. 1 lines 5-6): from step 1 on, the search stops after the
// first step whose best lies less than position_threshold from the previous step's best.
// min_spacing is set so fine that it never ends the search here. On seed 6 the bests of steps
// 1-4 move 0.25, 0.33, 0.17 and 0 m under the mean aggregation: 0.2 m stops after step 3, 1e-6 m
// after step 4 (sigma_base 2 m, for which these moves were measured).
TEST(Estimator, PositionThresholdStopsWhenTheBestMovesLittle) {
  NbvProblem pb = smallProblem(6);
  pb.params.aggregation = Aggregation::MeanTimesInverseCost;
  pb.params.sigma_base = 2;
  pb.params.min_spacing = pb.params.start_spacing / 1024;
  const auto run = [&](double threshold) {
    pb.params.position_threshold = threshold;
    const NbvResult r = estimateNbv(pb);
    EXPECT_TRUE(r.found);
    std::vector<double> moves;  // moves[k - 1]: step k's best from step k - 1's
    for (std::size_t k = 1; k < r.steps.size(); ++k)
      moves.push_back((r.steps[k].best.X_WP.translation() - r.steps[k - 1].best.X_WP.translation())
                          .head<2>()
                          .norm());
    EXPECT_GE(r.steps.size(), 2u) << threshold;
    EXPECT_GT(r.steps.back().hex_radius, pb.params.min_spacing) << threshold;
    EXPECT_LT(static_cast<int>(r.steps.size()), pb.params.max_iterations) << threshold;
    if (moves.empty()) return r;
    EXPECT_LT(moves.back(), threshold) << threshold;
    for (std::size_t k = 0; k + 1 < moves.size(); ++k) EXPECT_GE(moves[k], threshold) << threshold;
    return r;
  };
  const NbvResult coarse = run(0.2);
  const NbvResult tiny = run(1e-6);
  EXPECT_EQ(coarse.steps.size(), 4u);
  EXPECT_EQ(tiny.steps.size(), 5u);
  EXPECT_GT(tiny.steps.size(), coarse.steps.size());
  // The threshold only decides when to stop: the steps both ran are the same.
  for (std::size_t k = 0; k < coarse.steps.size(); ++k)
    EXPECT_EQ(coarse.steps[k].positions, tiny.steps[k].positions) << "step " << k;
}

// The paper's "doubled resolution e and halved area" (Sec. VI-C; box_rule halved_area): step k's
// box has side (map size) / sqrt(2)^k around step k - 1's best, not the halved extent's
// (map size) / 2^k, and with the radius halved it holds about twice the positions of step k - 1.
TEST(Estimator, HalvedAreaShrinksTheBoxBySqrtTwoPerStep) {
  NbvProblem pb = smallProblem(4);
  pb.params.box_rule = BoxRule::HalvedArea;
  const NbvResult r = estimateNbv(pb);
  ASSERT_EQ(r.steps.size(), 4u);  // 0.5 .. 0.0625 m
  bool beyond_halved_extent = false;
  for (std::size_t k = 1; k < r.steps.size(); ++k) {
    const Eigen::Vector2d centre = r.steps[k - 1].best.X_WP.translation().head<2>();
    const Eigen::Vector2d half = 0.5 * std::pow(0.5, 0.5 * k) * pb.map.size();
    const Eigen::Vector2d extent = 0.5 * std::pow(0.5, k) * pb.map.size();
    for (const auto& xy : r.steps[k].positions) {
      const Eigen::Array2d off = (xy - centre).cwiseAbs().array();
      EXPECT_TRUE((off <= half.array() + 1e-12).all()) << "step " << k;
      beyond_halved_extent = beyond_halved_extent || (off > extent.array() + 1e-12).any();
    }
  }
  EXPECT_TRUE(beyond_halved_extent);
  pb.params.box_rule = BoxRule::HalvedExtent;
  EXPECT_GT(r.candidates_rated, estimateNbv(pb).candidates_rated);
}

// Algo. 1 lines 1 and 5: V_A starts as the current view V_C, so step 0's best is compared with
// the current pivot too. A threshold larger than the map stops the search after step 0; without
// that first comparison it would run one more step.
TEST(Estimator, PositionThresholdComparesStepZeroWithTheCurrentView) {
  NbvProblem pb = smallProblem(6);
  pb.params.position_threshold = 100;
  const NbvResult r = estimateNbv(pb);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.steps.size(), 1u);
}

// Rating positions on several threads joins their results in position order: the same result
// bit for bit as one thread, for every aggregation.
TEST(Estimator, SameResultBitForBitOnAnyThreadCount) {
  for (Aggregation a : {Aggregation::WeightedSum, Aggregation::MeanTimesInverseCost,
                        Aggregation::SumTimesInverseCost}) {
    NbvProblem pb = smallProblem(6);
    pb.params.aggregation = a;
    const NbvResult one = estimateNbv(pb);
    ASSERT_TRUE(one.found);
    for (int threads : {2, 3, 7}) {
      pb.params.threads = threads;
      const NbvResult many = estimateNbv(pb);
      EXPECT_EQ(std::memcmp(one.best.X_WP.data(), many.best.X_WP.data(), sizeof(double) * 16), 0);
      EXPECT_EQ(std::memcmp(&one.best.reward, &many.best.reward, sizeof(double)), 0);
      EXPECT_EQ(one.best.types, many.best.types);
      EXPECT_EQ(one.candidates_rated, many.candidates_rated);
      ASSERT_EQ(one.steps.size(), many.steps.size());
      for (std::size_t k = 0; k < one.steps.size(); ++k) {
        EXPECT_EQ(one.steps[k].positions, many.steps[k].positions);
        EXPECT_EQ(std::memcmp(&one.steps[k].u_max, &many.steps[k].u_max, sizeof(double)), 0);
      }
      const NbvResult e1 = exhaustiveNbv(pb, 0.25);
      pb.params.threads = 1;
      const NbvResult e0 = exhaustiveNbv(pb, 0.25);
      EXPECT_EQ(std::memcmp(&e0.best.reward, &e1.best.reward, sizeof(double)), 0);
    }
  }
  NbvParameters bad;
  bad.threads = 0;
  EXPECT_THROW(requireValid(bad), std::invalid_argument);
}

TEST(Estimator, OriginalSpacingRuleIsSelectable) {
  NbvProblem pb = smallProblem(5);
  pb.params.spacing_rule = SpacingRule::Original;
  pb.params.stop_rule = StopRule::RatingChange;
  pb.params.max_iterations = 3;
  const NbvResult r = estimateNbv(pb);
  ASSERT_TRUE(r.found);
  for (std::size_t k = 0; k < r.steps.size(); ++k)
    EXPECT_DOUBLE_EQ(r.steps[k].hex_radius, hexRadius(std::pow(0.5, k), 0.3, 0.382));
  EXPECT_EQ(parseSpacingRule(toString(SpacingRule::Original)), SpacingRule::Original);
  EXPECT_THROW(parseSpacingRule("halving"), std::invalid_argument);
}

}  // namespace
}  // namespace asr::nbv
