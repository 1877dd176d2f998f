// PositionRater's scores per (orientation, type) against the plain per-pose formulas, in every
// stereo mode: the culled pose counts exactly (the mean aggregation divides by them), the
// utility sums to rounding (its shapes are fitted polynomials).
#include "core/nbv/position_rater.h"

#include <vector>

#include <gtest/gtest.h>

#include "core/geometry/stereo_frustum.h"
#include "core/nbv/random_problem.h"
#include "core/nbv/utility.h"
#include "core/robot/inverse_kinematics.h"

namespace asr::nbv {
namespace {

TEST(PositionRater, CountsAndUtilitiesPerTypeInEveryStereoMode) {
  RandomProblemSpec spec;
  spec.poses = 400;
  for (StereoMode mode :
       {StereoMode::Both, StereoMode::Either, StereoMode::Left, StereoMode::Right}) {
    NbvProblem pb = randomProblem(spec, 5);
    pb.params.aggregation = Aggregation::MeanTimesInverseCost;
    pb.params.stereo_mode = mode;
    const ViewIndex index(pb.params);
    const auto& orientations = index.orientations();
    PositionRater rater(pb.poses, {}, index, pb.params);
    const int types = static_cast<int>(pb.poses.types().size());
    PositionRating out;
    int compared = 0;
    const Eigen::Vector3d c = pb.poses.poses()[0].X_WB.translation();
    for (double dx = -1.5; dx <= 1.5; dx += 0.75)
      for (double dy = -1.5; dy <= 1.5; dy += 0.75) {
        const Eigen::Vector2d xy(c.x() + dx, c.y() + dy);
        rater.rate(xy, out);
        std::vector<double> fast_u(orientations.size() * types, 0.0);
        std::vector<int> fast_n(orientations.size() * types, -1);  // -1: no score reported
        for (std::size_t i = 0; i < out.orientations.size(); ++i)
          for (int k = out.offsets[i]; k < out.offsets[i + 1]; ++k) {
            const TypeScore& s = out.scores[k];
            fast_u[out.orientations[i] * types + s.type] = s.utility_sum;
            fast_n[out.orientations[i] * types + s.type] = s.pose_count;
          }
        for (std::size_t q = 0; q < orientations.size(); ++q) {
          const Pose3 X = reachablePivotPose(pb.params.mount, xy.x(), xy.y(),
                                             orientations[q].azimuth, orientations[q].tilt);
          const StereoFrustum frustum(X, pb.params.mount.stereo_baseline, pb.params.frustum);
          std::vector<double> u(types, 0.0);
          std::vector<int> n(types, 0);
          for (const PredictedPose& p : pb.poses.poses()) {
            const Eigen::Vector3d x_p = p.X_WB.translation();
            if (!frustum.contains(x_p, mode)) continue;
            ++n[p.type];
            u[p.type] += poseUtility(X.translation(), X.linear().col(0), x_p, p.lines_W, p.active,
                                     pb.params);
          }
          for (int t = 0; t < types; ++t) {
            const std::size_t slot = q * types + t;
            ASSERT_NEAR(fast_u[slot], u[t], 1e-9) << "q " << q << " type " << t;
            if (u[t] > 0) {
              ASSERT_EQ(fast_n[slot], n[t]) << "q " << q << " type " << t;
              ++compared;
            }
          }
        }
      }
    EXPECT_GT(compared, 20) << "stereo mode " << static_cast<int>(mode);
  }
}

}  // namespace
}  // namespace asr::nbv
