// The paper's loop (strategy asr-paper, AsrParameters::usePapersLoop; docs/asr-loop.md, "The
// paper's loop"): every choice of the paper is set, and each one that can change a result does
// what Sec. VI and Algorithms 1-3 say.
#include <gtest/gtest.h>

#include <cmath>

#include "core/asr/asr_parameters.h"
#include "core/asr/seen_lines.h"
#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"
#include "core/nbv/inverse_cost.h"
#include "core/nbv/object_set.h"
#include "core/nbv/random_problem.h"
#include "core/robot/kinematics.h"

namespace asr {
namespace {

AsrParameters papers() {
  AsrParameters p;
  p.usePapersLoop();
  return p;
}

// Each choice against asr's default, which differs: a choice usePapersLoop does not apply fails.
TEST(PapersLoop, SetsEveryChoiceOfThePaper) {
  const AsrParameters ours;
  const AsrParameters paper = papers();
  // Nothing past the paper (docs/asr-loop.md, "A search that does not give up").
  EXPECT_TRUE(ours.direct_search && !paper.direct_search);
  EXPECT_EQ(paper.widening_steps, 0);
  EXPECT_TRUE(ours.place_on_support && !paper.place_on_support);
  EXPECT_TRUE(ours.occlusion_by_found_objects && !paper.occlusion_by_found_objects);
  EXPECT_TRUE(ours.aim_views && !paper.aim_views);
  EXPECT_EQ(paper.nbv_retries, 0);
  // Sec. VI-B: updateSet on the poses in the frustum, updateSet(V_N) when V_C retires nothing.
  EXPECT_EQ(paper.seen_test, SeenTest::Centre);
  EXPECT_EQ(paper.update_fallback, UpdateFallback::Nbv);
  // Algorithm 1.
  EXPECT_EQ(paper.nbv.spacing_rule, nbv::SpacingRule::Doubling);
  EXPECT_EQ(paper.nbv.box_rule, nbv::BoxRule::HalvedArea);
  EXPECT_EQ(paper.nbv.stop_rule, nbv::StopRule::PositionChange);
  EXPECT_DOUBLE_EQ(paper.nbv.position_threshold, 0.05);
  EXPECT_DOUBLE_EQ(paper.nbv.min_spacing, 1.0 / 128);
  EXPECT_TRUE(ours.nbv.refine_other_set && !paper.nbv.refine_other_set);
  // Algorithm 2 and Sec. VI-C.
  EXPECT_EQ(paper.nbv.object_set_search, nbv::ObjectSetSearch::PowerSet);
  EXPECT_EQ(paper.nbv.aggregation, nbv::Aggregation::MeanTimesInverseCost);
  EXPECT_EQ(paper.nbv.line_reference, nbv::LineReference::OpticalAxis);
  // Algorithm 3, with the original's sigma.
  EXPECT_EQ(paper.nbv.cost_terms, nbv::CostTerms::Paper);
  EXPECT_DOUBLE_EQ(paper.nbv.sigma_base, 2.0);
  for (const auto* p : {&ours, &paper}) {
    EXPECT_TRUE(p->StateMachineParameters::validate().empty());
    EXPECT_TRUE(p->nbv.validate().empty());
  }
  // The same choices as asr where the paper follows the original or says nothing.
  EXPECT_EQ(paper.instance_selection, InstanceSelection::Greedy);
  EXPECT_EQ(paper.filter_viewports, ours.filter_viewports);
  EXPECT_EQ(paper.min_utility_for_moving, ours.min_utility_for_moving);
  EXPECT_EQ(paper.nbv.start_spacing, ours.nbv.start_spacing);
  EXPECT_EQ(paper.nbv.stereo_mode, ours.nbv.stereo_mode);
}

// Algo. 2 line 9 with the paper's u, the mean over the culled poses of the set: of a view holding
// two types (U = 3 over 4 poses, U = 2 over 2), the paper searches the one with the better mean
// alone, r = 1 * (100 + 10 * 2/3) / 157; asr's sum searches both.
TEST(PapersLoop, RewardsTheMeanUtilityNotTheSum) {
  const std::vector<nbv::TypeScore> s{{0, 3.0, 4, 3.0}, {1, 2.0, 2, 3.0}};
  const double wm = 100, total = 9, u_max = 10;
  const nbv::ObjectSetChoice paper = nbv::chooseObjectSet(s, wm, total, u_max, papers().nbv);
  EXPECT_EQ(paper.types, std::vector<int>{1});
  EXPECT_NEAR(paper.utility, 1.0, 1e-15);
  EXPECT_NEAR(paper.reward, (100 + 10 * 2.0 / 3) / 157, 1e-14);
  EXPECT_EQ(nbv::chooseObjectSet(s, wm, total, u_max, AsrParameters().nbv).types,
            (std::vector<int>{0, 1}));
}

// Algo. 3: driving 2 m straight back keeps the heading, so i_n = w_q (1 - 0) under the paper's
// terms (the original's counts the two half turns: 0), i_p sums both axes, and i_d's Gaussian
// has the original's sigma = 2 m: exp(-4 / 8).
TEST(PapersLoop, CostsAreAlgorithmThrees) {
  const RobotConfiguration from{0, 0, 0, 0, 0};
  const RobotConfiguration to{-2, 0, 0, degToRad(10), degToRad(-35)};
  const nbv::InverseCosts paper = nbv::movementInverseCosts(from, to, papers().nbv);
  EXPECT_NEAR(paper.base_rotation, 1.0, 1e-15);
  EXPECT_NEAR(paper.base_distance, std::exp(-0.5), 1e-15);
  EXPECT_EQ(paper.ptu_axis, nbv::PtuAxis::Both);
  EXPECT_NEAR(paper.weighted_movement, 135 * std::exp(-0.5) + 1.25 + 10, 1e-12);
  EXPECT_NEAR(nbv::movementInverseCosts(from, to, AsrParameters().nbv).base_rotation, 0.0, 1e-15);
}

// Algorithm 1 as the paper writes it: one search, the resolution doubled and the area halved per
// step, ending at the first step whose best lies less than 5 cm from the one before (step 0's
// from the current view), before the cost floor. On seed 6 it ends after 5 steps at 1/32 m,
// where asr's settings run 4 to 1/16 m.
TEST(PapersLoop, AlgorithmOneStopsAtTheThresholdWithHalvedAreas) {
  nbv::RandomProblemSpec spec;
  spec.poses = 400;
  nbv::NbvProblem pb = nbv::randomProblem(spec, 6);
  static_cast<nbv::NbvSettings&>(pb.params) = papers().nbv;
  const nbv::NbvResult r = nbv::estimateNbv(pb);
  ASSERT_TRUE(r.found);
  Eigen::Vector2d previous = cameraPoses(pb.params.mount, pb.current).X_WP.translation().head<2>();
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const Eigen::Vector2d best = r.steps[k].best.X_WP.translation().head<2>();
    EXPECT_DOUBLE_EQ(r.steps[k].hex_radius, 0.5 / std::pow(2.0, k));
    const Eigen::Vector2d half = 0.5 * std::pow(0.5, 0.5 * k) * pb.map.size();
    for (const auto& xy : r.steps[k].positions)
      EXPECT_TRUE(k == 0 || ((xy - previous).cwiseAbs().array() <= half.array() + 1e-12).all());
    const double moved = (best - previous).norm();
    if (k + 1 < r.steps.size()) {
      EXPECT_GE(moved, 0.05) << "step " << k;
    } else {
      EXPECT_LT(moved, 0.05) << "step " << k;
    }
    previous = best;
  }
  EXPECT_GT(r.steps.back().hex_radius, pb.params.min_spacing);
  EXPECT_EQ(r.steps.size(), 5u);
  EXPECT_TRUE(r.best.X_WP.isApprox(r.steps.back().best.X_WP));
  static_cast<nbv::NbvSettings&>(pb.params) = AsrParameters().nbv;
  EXPECT_EQ(nbv::estimateNbv(pb).steps.size(), 4u);
}

// Sec. VI-B with the paper's choices: a pose whose centre the reached view holds loses its lines
// though its box does not fit; a reached view that held nothing retires at the NBV instead.
TEST(PapersLoop, UpdatesTheSetAsSectionSixBSays) {
  const AsrParameters paper = papers();
  nbv::PredictedPoses cloud;
  std::vector<Eigen::Vector3d> lines;
  for (int i = 0; i < 10; ++i) lines.emplace_back(std::cos(i * 0.6), std::sin(i * 0.6), 0.0);
  cloud.addType({"tall", lines, 3.0, 0});
  cloud.addPose(0, "1", makePlanarPose(1, 1, 0, 0.75), 0);
  const std::vector<Eigen::Vector3d> tall{{0.1, 0.1, 0.5}};  // taller than the frustum at 1.1 m
  const Pose3 nbv_view = lookAt({1, 0.0, 1.3}, {1, 1, 0.75});
  const Pose3 missed = lookAt({1, 0.0, 1.3}, {-1, 1, 0.75});
  std::string where;
  nbv::PredictedPoses seen = cloud;
  EXPECT_GT(retireAfterSearch(seen, nbv_view, missed, {0}, tall, paper.seen_test,
                              paper.update_fallback, paper.nbv, {}, where),
            0);
  EXPECT_EQ(where, "the current view");
  nbv::PredictedPoses aimed = cloud;
  EXPECT_GT(retireAfterSearch(aimed, missed, nbv_view, {0}, tall, paper.seen_test,
                              paper.update_fallback, paper.nbv, {}, where),
            0);
  EXPECT_EQ(where, "the NBV");
  const AsrParameters ours;
  nbv::PredictedPoses box = cloud;
  EXPECT_EQ(retireAfterSearch(box, missed, nbv_view, {0}, tall, ours.seen_test,
                              ours.update_fallback, ours.nbv, {}, where),
            0);
}

}  // namespace
}  // namespace asr
