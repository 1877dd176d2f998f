#include "core/asr/seen_lines.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry/camera_convention.h"
#include "core/geometry/stereo_frustum.h"
#include "core/nbv/occlusion.h"

namespace asr {

std::vector<Eigen::Vector3d> boxSizesOf(const nbv::PredictedPoses& cloud,
                                        const IdentityCatalogue& catalogue) {
  std::vector<Eigen::Vector3d> sizes;
  for (const auto& t : cloud.types()) sizes.push_back(catalogue.type(TypeId{t.id}).size);
  return sizes;
}

int retireLinesSeenFrom(nbv::PredictedPoses& cloud, const Pose3& X_WP,
                        const std::vector<int>& types, const std::vector<Eigen::Vector3d>& sizes,
                        const nbv::NbvParameters& params,
                        const std::vector<OrientedBox>& occluders) {
  const StereoFrustum frustum(X_WP, params.mount.stereo_baseline, params.frustum);
  const Eigen::Vector3d camera = X_WP.translation();
  const Eigen::Vector3d minus_axis = -viewDirection(X_WP);
  const double cos_threshold = std::cos(params.update_angle_threshold);
  int retired = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const nbv::PredictedPose& p = cloud.poses()[i];
    if (!types.empty() && std::find(types.begin(), types.end(), p.type) == types.end()) continue;
    if (p.activeCount() == 0) continue;
    const Eigen::Vector3d half = 0.5 * sizes.at(p.type);
    bool inside = true;
    for (int c = 0; c < 8 && inside; ++c) {
      const Eigen::Vector3d corner_B((c & 1) ? half.x() : -half.x(), (c & 2) ? half.y() : -half.y(),
                                     (c & 4) ? half.z() : -half.z());
      inside = frustum.contains(p.X_WB * corner_B, params.stereo_mode);
    }
    if (!inside) continue;
    const Eigen::Vector3d x_p = p.X_WB.translation();
    if (nbv::hiddenBy(occluders, camera, x_p)) continue;
    const Eigen::Vector3d ref = params.line_reference == nbv::LineReference::Ray
                                    ? Eigen::Vector3d((camera - x_p).normalized())
                                    : minus_axis;
    for (std::size_t k = 0; k < p.lines_W.size(); ++k)
      if (p.active[k] && p.lines_W[k].dot(ref) > cos_threshold) {
        cloud.setActive(i, k, false);
        ++retired;
      }
  }
  return retired;
}

int retireLinesSeen(nbv::PredictedPoses& cloud, const Pose3& X_WP, const std::vector<int>& types,
                    const std::vector<Eigen::Vector3d>& sizes, SeenTest test,
                    const nbv::NbvParameters& params, const std::vector<OrientedBox>& occluders) {
  if (test == SeenTest::WholeBox)
    return retireLinesSeenFrom(cloud, X_WP, types, sizes, params, occluders);
  return cloud.updateSet(X_WP, types, params, occluders).deactivated;
}

int retireAfterSearch(nbv::PredictedPoses& cloud, const Pose3& X_WC, const Pose3& X_WN,
                      const std::vector<int>& types, const std::vector<Eigen::Vector3d>& sizes,
                      SeenTest test, UpdateFallback fallback, const nbv::NbvParameters& params,
                      const std::vector<OrientedBox>& occluders, std::string& where) {
  where = "the current view";
  const int retired = retireLinesSeen(cloud, X_WC, types, sizes, test, params, occluders);
  if (retired > 0) return retired;
  if (fallback == UpdateFallback::Nbv) {
    where = "the NBV";
    return cloud.updateSet(X_WN, types, params, occluders).deactivated;
  }
  where = "the current view (box centres)";
  return cloud.updateSet(X_WC, types, params, occluders).deactivated;
}

}  // namespace asr
