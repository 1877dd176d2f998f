#include "core/asr/detection_filter.h"

#include <algorithm>

#include <Eigen/Geometry>

namespace asr {

FilteredDetections keepInViewPair(const std::vector<Detection>& detections,
                                  const CameraPoses& cameras, const FrustumParams& frustum,
                                  const IdentityCatalogue& catalogue) {
  const Frustum left(cameras.X_WL, frustum), right(cameras.X_WRc, frustum);
  FilteredDetections out;
  for (const Detection& d : detections) {
    const Eigen::Vector3d size = catalogue.type(catalogue.typeOf(d.object)).size;
    // The box stands on the object's origin (docs/assets.md): its centre, then its corners.
    std::vector<Eigen::Vector3d> points_O{Eigen::Vector3d(0, 0, size.z() / 2)};
    for (const double x : {-0.5, 0.5})
      for (const double y : {-0.5, 0.5})
        for (const double z : {0.0, 1.0})
          points_O.emplace_back(x * size.x(), y * size.y(), z * size.z());
    const bool inside = std::any_of(points_O.begin(), points_O.end(), [&](const auto& p_O) {
      const Eigen::Vector3d p_W = d.X_WO * p_O;
      return left.contains(p_W) || right.contains(p_W);
    });
    (inside ? out.kept : out.rejected).push_back(d);
  }
  return out;
}

std::string rejectionNote(const FilteredDetections& filtered, const IdentityCatalogue& catalogue) {
  if (filtered.rejected.empty()) return "";
  std::string names;
  for (const Detection& d : filtered.rejected)
    names += (names.empty() ? "" : ", ") + catalogue.objectName(d.object);
  return "; rejected " + names + " outside the view pair";
}

}  // namespace asr
