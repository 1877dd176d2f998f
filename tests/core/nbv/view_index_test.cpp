// The ViewIndex: its cube-map lists never miss an orientation whose frustum holds a pose (in
// every stereo mode and for both aggregations), an estimation with a prebuilt index is the
// estimation without one bit for bit, and an index built for another sensor is refused.
#include "core/nbv/view_index.h"

#include <algorithm>
#include <cstring>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/geometry/stereo_frustum.h"
#include "core/nbv/nbv_estimator.h"
#include "core/nbv/random_problem.h"
#include "core/robot/inverse_kinematics.h"

namespace asr::nbv {
namespace {

// Random points around a position, denser near the robot where the stereo overlap is narrow.
TEST(ViewIndex, ListsHoldEveryOrientationWhoseFrustumHoldsThePose) {
  for (Aggregation aggregation : {Aggregation::MeanTimesInverseCost, Aggregation::WeightedSum,
                                  Aggregation::SumTimesInverseCost})
    for (StereoMode mode :
         {StereoMode::Both, StereoMode::Either, StereoMode::Left, StereoMode::Right}) {
      NbvParameters params;
      params.aggregation = aggregation;
      params.stereo_mode = mode;
      const ViewIndex index(params);
      std::mt19937_64 rng(7);
      std::uniform_real_distribution<double> unit(-1.0, 1.0), radius(0.3, 1.7);
      int inside = 0;
      for (int sample = 0; sample < 4000; ++sample) {
        const Eigen::Vector3d dir =
            Eigen::Vector3d(unit(rng), unit(rng), 0.6 * unit(rng)).normalized();
        const double dist = radius(rng);
        const Eigen::Vector3d d = dist * dir;  // from the reference point at (0, 0, z_ref)
        if (dist > index.reach() || dist < index.nearest()) continue;
        const int cell = index.cellOf(dir), band = index.bandOf(dist);
        const Eigen::Vector3d p_W(d.x(), d.y(), d.z() + index.referenceHeight());
        for (int q = 0; q < static_cast<int>(index.orientations().size()); ++q) {
          const OrientationSample& o = index.orientations()[q];
          const Pose3 X_WP = reachablePivotPose(params.mount, 0, 0, o.azimuth, o.tilt);
          const StereoFrustum frustum(X_WP, params.mount.stereo_baseline, params.frustum);
          if (!frustum.contains(p_W, mode)) continue;
          // Without the mean's counts only the ua cone matters: poses outside it may be left out.
          const Eigen::Vector3d e = p_W - X_WP.translation();
          if (aggregation != Aggregation::MeanTimesInverseCost &&
              e.normalized().dot(o.axis) <= std::cos(0.5 * params.frustum.fovy))
            continue;
          ++inside;
          EXPECT_NE(std::find(index.listBegin(cell, band), index.listEnd(cell, band), q),
                    index.listEnd(cell, band))
              << "orientation " << q << " missing from cell " << cell << " band " << band;
        }
      }
      EXPECT_GT(inside, 200);
    }
}

TEST(ViewIndex, PrebuiltIndexGivesTheSameEstimateBitForBit) {
  const NbvProblem pb = randomProblem(c2LikeSpec(), 4);
  const ViewIndex index(pb.params);
  const NbvResult a = estimateNbv(pb), b = estimateNbv(pb, index), c = estimateNbv(pb, index);
  ASSERT_TRUE(a.found);
  for (const NbvResult* r : {&b, &c}) {
    EXPECT_EQ(std::memcmp(a.best.X_WP.data(), r->best.X_WP.data(), sizeof(double) * 16), 0);
    EXPECT_EQ(std::memcmp(&a.best.reward, &r->best.reward, sizeof(double)), 0);
    EXPECT_EQ(a.candidates_rated, r->candidates_rated);
    EXPECT_EQ(a.best.types, r->best.types);
  }
}

TEST(ViewIndex, PrebuiltIndexGivesTheSameExhaustiveResult) {
  RandomProblemSpec spec;
  spec.poses = 300;
  const NbvProblem pb = randomProblem(spec, 6);
  const ViewIndex index(pb.params);
  const NbvResult a = exhaustiveNbv(pb, 0.25), b = exhaustiveNbv(pb, 0.25, index);
  ASSERT_TRUE(a.found);
  EXPECT_EQ(std::memcmp(a.best.X_WP.data(), b.best.X_WP.data(), sizeof(double) * 16), 0);
  EXPECT_EQ(std::memcmp(&a.best.reward, &b.best.reward, sizeof(double)), 0);
  EXPECT_EQ(a.candidates_rated, b.candidates_rated);
}

TEST(ViewIndex, RefusesParametersItWasNotBuiltFor) {
  NbvProblem pb = randomProblem(c2LikeSpec(), 4);
  const ViewIndex index(pb.params);
  EXPECT_TRUE(index.compatibleWith(pb.params));
  // Weights, grids and stop rules are not part of the index.
  NbvParameters other = pb.params;
  other.omega_base = 3;
  other.start_spacing = 0.25;
  other.max_iterations = 2;
  EXPECT_TRUE(index.compatibleWith(other));
  // The sensor, the PTU, the orientations and the utility switches are.
  const auto changed = [&](auto change) {
    NbvParameters p = pb.params;
    change(p);
    return !index.compatibleWith(p);
  };
  EXPECT_TRUE(changed([](NbvParameters& p) { p.frustum.fcp = 2.0; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.frustum.fovx *= 1.1; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.mount.stereo_baseline = 0.2; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.stereo_mode = StereoMode::Either; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.ptu.tilt_min = -0.5; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.mount.pivot_offset_T.z() = 0.1; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.sphere_samples = 128; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.normal_angle_threshold = 0.5; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.line_reference = LineReference::OpticalAxis; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.use_side_utility = false; }));
  EXPECT_TRUE(changed([](NbvParameters& p) { p.aggregation = Aggregation::WeightedSum; }));
  pb.params.frustum.fcp = 2.0;
  EXPECT_THROW(estimateNbv(pb, index), std::invalid_argument);
  EXPECT_THROW(exhaustiveNbv(pb, 0.25, index), std::invalid_argument);
}

}  // namespace
}  // namespace asr::nbv
