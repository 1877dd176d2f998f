#include "core/ism/shortest_path_predictor.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/common/random.h"

namespace asr::ism {

ShortestPathPredictor::ShortestPathPredictor(const SceneModelSet& models, int scene,
                                             const ShortestPathParams& params)
    : PosePredictor(models, scene), params_(params) {
  if (params.poses_per_object <= 0)
    throw std::invalid_argument("ShortestPathPredictor: poses_per_object must be > 0, is " +
                                std::to_string(params.poses_per_object));
  const IsmTree& t = tree();
  paths_.resize(leafObjects().size());
  std::vector<bool> assigned(leafObjects().size(), false);

  // Breadth first: every ISM with the edges leading to it from the root.
  std::vector<std::pair<int, std::vector<int>>> queue{{t.root, {}}};
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const int ism = queue[k].first;
    const std::vector<int> above = queue[k].second;
    const auto& members = t.isms[ism].members;
    for (std::size_t m = 0; m < members.size(); ++m) {
      std::vector<int> path = above;
      path.push_back(edgeOf(ism, static_cast<int>(m)));
      if (members[m].isChildIsm()) {
        queue.emplace_back(members[m].child_ism, std::move(path));
        continue;
      }
      const auto leaf = std::find(leafObjects().begin(), leafObjects().end(), members[m].object);
      const std::size_t index = leaf - leafObjects().begin();
      if (assigned[index]) continue;
      assigned[index] = true;
      paths_[index] = PredictionPath{members[m].object, std::move(path)};
    }
  }
}

std::vector<PredictedPose> ShortestPathPredictor::predict(const Pose3& X_WF,
                                                          const std::vector<ObjectKey>& found,
                                                          std::mt19937_64& rng) const {
  std::vector<PredictedPose> cloud;
  std::vector<int> votes;
  for (const PredictionPath& path : paths_) {
    if (isFound(path.leaf, found)) continue;
    votes.resize(path.edges.size());
    for (int n = 0; n < params_.poses_per_object; ++n) {
      for (std::size_t k = 0; k < path.edges.size(); ++k) {
        const int count = static_cast<int>(edges()[path.edges[k]].T_Fo.size());
        votes[k] = uniformInt(rng, 0, count - 1);
      }
      cloud.push_back({path.leaf.type, path.leaf.instance, poseAlong(X_WF, path, votes.data())});
    }
  }
  return cloud;
}

}  // namespace asr::ism
