// PositionRater's scores per (orientation, type) against the plain per-pose formulas, in every
// stereo mode: the culled pose counts exactly (the mean aggregation divides by them), the
// utility sums to rounding (its shapes are fitted polynomials).
#include "core/nbv/position_rater.h"

#include <vector>

#include <gtest/gtest.h>

#include "core/geometry/stereo_frustum.h"
#include "core/nbv/occlusion.h"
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

// With found objects' boxes among the poses, the rater adds no utility for a pose hidden from an
// orientation's pivot (hiddenBy, core/nbv/occlusion.h) and counts it as before: the plain
// formulas with the same rule agree, and the boxes do hide some of what was seen without them.
TEST(PositionRater, PosesHiddenBehindFoundObjectsAddNoUtility) {
  RandomProblemSpec spec;
  spec.poses = 400;
  NbvProblem pb = randomProblem(spec, 5);
  pb.params.aggregation = Aggregation::MeanTimesInverseCost;
  std::vector<OrientedBox> occluders;
  for (std::size_t i = 0; i < pb.poses.size(); i += 40) {
    OrientedBox b;
    b.X_WB = Pose3(Eigen::Translation3d(pb.poses.poses()[i].X_WB.translation() +
                                        Eigen::Vector3d(0.15, 0.05, 0.0)));
    b.size = Eigen::Vector3d(0.12, 0.25, 0.3);
    occluders.push_back(b);
  }
  const ViewIndex index(pb.params);
  const auto& orientations = index.orientations();
  PositionRater open(pb.poses, {}, index, pb.params);
  PositionRater hidden(pb.poses, {}, index, pb.params, occluders);
  const int types = static_cast<int>(pb.poses.types().size());
  const auto slots = [&](PositionRater& rater, const Eigen::Vector2d& xy) {
    PositionRating out;
    rater.rate(xy, out);
    std::vector<double> u(orientations.size() * types, 0.0);
    std::vector<int> n(orientations.size() * types, 0);
    for (std::size_t i = 0; i < out.orientations.size(); ++i)
      for (int k = out.offsets[i]; k < out.offsets[i + 1]; ++k) {
        u[out.orientations[i] * types + out.scores[k].type] = out.scores[k].utility_sum;
        n[out.orientations[i] * types + out.scores[k].type] = out.scores[k].pose_count;
      }
    return std::pair{u, n};
  };
  int reduced = 0, compared = 0;
  const Eigen::Vector3d c = pb.poses.poses()[0].X_WB.translation();
  for (double dx = -1.5; dx <= 1.5; dx += 0.75)
    for (double dy = -1.5; dy <= 1.5; dy += 0.75) {
      const Eigen::Vector2d xy(c.x() + dx, c.y() + dy);
      const auto [u_open, n_open] = slots(open, xy);
      const auto [u_hidden, n_hidden] = slots(hidden, xy);
      for (std::size_t q = 0; q < orientations.size(); ++q) {
        const Pose3 X = reachablePivotPose(pb.params.mount, xy.x(), xy.y(), orientations[q].azimuth,
                                           orientations[q].tilt);
        const StereoFrustum frustum(X, pb.params.mount.stereo_baseline, pb.params.frustum);
        std::vector<double> u(types, 0.0);
        for (const PredictedPose& p : pb.poses.poses()) {
          const Eigen::Vector3d x_p = p.X_WB.translation();
          if (!frustum.contains(x_p, pb.params.stereo_mode)) continue;
          if (hiddenBy(occluders, X.translation(), x_p)) continue;
          u[p.type] +=
              poseUtility(X.translation(), X.linear().col(0), x_p, p.lines_W, p.active, pb.params);
        }
        for (int t = 0; t < types; ++t) {
          const std::size_t slot = q * types + t;
          ASSERT_NEAR(u_hidden[slot], u[t], 1e-9) << "q " << q << " type " << t;
          if (u[t] > 0) {
            ASSERT_EQ(n_hidden[slot], n_open[slot]) << "q " << q << " type " << t;
            ++compared;
          }
          reduced += u_hidden[slot] < u_open[slot] - 1e-9;
        }
      }
    }
  EXPECT_GT(compared, 20);
  EXPECT_GT(reduced, 20);
}

}  // namespace
}  // namespace asr::nbv
