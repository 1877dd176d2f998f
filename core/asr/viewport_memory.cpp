#include "core/asr/viewport_memory.h"

#include <algorithm>

#include "core/asr/prediction_cloud.h"
#include "core/asr/seen_lines.h"

namespace asr {

void ViewportMemory::add(const Pose3& X_WP, std::vector<TypeId> types) {
  views_.push_back({X_WP, std::move(types)});
}

std::vector<TypeId> ViewportMemory::unsearchedTypes(const Pose3& X_WP,
                                                    const std::vector<TypeId>& types,
                                                    double distance, double angle) const {
  const Eigen::Quaterniond q = orientationOf(X_WP);
  std::vector<TypeId> left;
  for (const auto& t : types) {
    bool searched = false;
    for (const auto& v : views_) {
      if ((v.X_WP.translation() - X_WP.translation()).norm() > distance) continue;
      if (orientationOf(v.X_WP).angularDistance(q) > angle) continue;
      if (std::find(v.types.begin(), v.types.end(), t) != v.types.end()) {
        searched = true;
        break;
      }
    }
    if (!searched) left.push_back(t);
  }
  return left;
}

int ViewportMemory::replayOn(nbv::PredictedPoses& cloud, const std::vector<Eigen::Vector3d>& sizes,
                             SeenTest test, const nbv::NbvParameters& params,
                             const std::vector<OrientedBox>& occluders) const {
  int retired = 0;
  for (const auto& v : views_) {
    const std::vector<int> types = typeIndices(cloud, v.types);
    if (types.empty()) continue;  // an empty list would mean every type
    retired += retireLinesSeen(cloud, v.X_WP, types, sizes, test, params, occluders);
  }
  return retired;
}

}  // namespace asr
