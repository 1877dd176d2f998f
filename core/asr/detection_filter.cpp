#include "core/asr/detection_filter.h"

#include <Eigen/Geometry>

namespace asr {

FilteredDetections keepInViewPair(const std::vector<Detection>& detections,
                                  const CameraPoses& cameras, const FrustumParams& frustum,
                                  const IdentityCatalogue& catalogue) {
  const Frustum left(cameras.X_WL, frustum), right(cameras.X_WRc, frustum);
  FilteredDetections out;
  for (const Detection& d : detections) {
    const Eigen::Vector3d centre_W =
        d.X_WO * catalogue.type(catalogue.typeOf(d.object)).boxO().center();
    (left.contains(centre_W) || right.contains(centre_W) ? out.kept : out.rejected).push_back(d);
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
