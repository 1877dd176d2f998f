#include "core/asr/view_aiming.h"

#include <algorithm>

#include "core/geometry/camera_convention.h"
#include "core/geometry/stereo_frustum.h"
#include "core/robot/inverse_kinematics.h"

namespace asr {

std::optional<nbv::RatedView> aimAtPredictions(const nbv::NbvProblem& problem,
                                               const nbv::NbvResult& result) {
  if (!result.found || result.steps.empty()) return std::nullopt;
  const nbv::RatedView& best = result.best;
  const nbv::NbvParameters& p = problem.params;
  const StereoFrustum view(best.X_WP, p.mount.stereo_baseline, p.frustum);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (const auto& pose : problem.poses.poses()) {
    if (std::find(best.types.begin(), best.types.end(), pose.type) == best.types.end()) continue;
    if (!pose.lines_W.empty() && pose.activeCount() == 0) continue;
    const Eigen::Vector3d x = pose.X_WB.translation();
    if (!view.contains(x, p.stereo_mode)) continue;
    sum += x;
    ++count;
  }
  if (count == 0) return std::nullopt;
  const Eigen::Vector3d target = sum / count;

  // The pivot's height depends on the tilt: a few fixed-point steps settle it (mm after two).
  const Eigen::Vector2d xy = best.X_WP.translation().head<2>();
  double tilt = best.configuration.tilt, azimuth = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d pivot(xy.x(), xy.y(), pivotHeight(p.mount, tilt));
    const Eigen::Vector3d d = target - pivot;
    tilt = tiltOf(d);
    azimuth = azimuthOf(d);
  }
  if (tilt < p.ptu.tilt_min || tilt > p.ptu.tilt_max) return std::nullopt;
  const Pose3 X_WP = reachablePivotPose(p.mount, xy.x(), xy.y(), azimuth, tilt);
  nbv::RatedView aimed = nbv::rateView(problem, X_WP, result.steps.back().u_max);
  // The sum forms' normalised utilities may have different U_max (rateView), their sums not.
  const bool mean = p.aggregation == nbv::Aggregation::MeanTimesInverseCost;
  if (aimed.types.empty() ||
      (mean ? aimed.utility < best.utility : aimed.utility_sum < best.utility_sum))
    return std::nullopt;
  return aimed;
}

}  // namespace asr
