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
    // The type's box (ObjectType::boxO: `size` standing on the origin, or `box`): its centre,
    // then its corners.
    const Eigen::AlignedBox3d box_O = catalogue.type(catalogue.typeOf(d.object)).boxO();
    std::vector<Eigen::Vector3d> points_O{box_O.center()};
    for (int c = 0; c < 8; ++c)
      points_O.push_back(box_O.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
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
