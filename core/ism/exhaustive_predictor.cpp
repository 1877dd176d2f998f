#include "core/ism/exhaustive_predictor.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

#include "core/common/random.h"

namespace asr::ism {

ExhaustivePredictor::ExhaustivePredictor(const SceneModelSet& models, int scene,
                                         const ExhaustiveParams& params)
    : PosePredictor(models, scene), params_(params) {
  if (params.max_poses <= 0)
    throw std::invalid_argument("ExhaustivePredictor: max_poses must be > 0, is " +
                                std::to_string(params.max_poses));
  for (const ObjectKey& leaf : leafObjects()) leaf_paths_.push_back({leaf, {}, {}});
  std::vector<int> above;
  collectPaths(tree().root, above);
  for (LeafPaths& lp : leaf_paths_)
    for (const PredictionPath& path : lp.paths) {
      double count = 1.0;
      for (int e : path.edges) count *= votesOn(e);
      lp.counts.push_back(count);
    }
}

int ExhaustivePredictor::votesOn(int edge) const {
  const PredictionEdge& e = edges()[edge];
  return e.reference ? 1 : static_cast<int>(e.T_Fo.size());
}

void ExhaustivePredictor::collectPaths(int ism, std::vector<int>& above) {
  const auto& members = tree().isms[ism].members;
  for (std::size_t m = 0; m < members.size(); ++m) {
    above.push_back(edgeOf(ism, static_cast<int>(m)));
    if (members[m].isChildIsm()) {
      collectPaths(members[m].child_ism, above);
    } else {
      for (LeafPaths& lp : leaf_paths_)
        if (lp.leaf == members[m].object) lp.paths.push_back({lp.leaf, above});
    }
    above.pop_back();
  }
}

double ExhaustivePredictor::combinationCount(int leaf) const {
  const auto& counts = leaf_paths_.at(leaf).counts;
  return std::accumulate(counts.begin(), counts.end(), 0.0);
}

std::vector<PredictedPose> ExhaustivePredictor::predict(const Pose3& X_WF,
                                                        const std::vector<ObjectKey>& found,
                                                        std::mt19937_64& rng) const {
  std::vector<PredictedPose> cloud;
  std::vector<int> votes;
  for (std::size_t l = 0; l < leaf_paths_.size(); ++l) {
    const LeafPaths& lp = leaf_paths_[l];
    if (isFound(lp.leaf, found)) continue;
    const double total = combinationCount(static_cast<int>(l));
    auto emit = [&](const PredictionPath& path) {
      cloud.push_back({lp.leaf.type, lp.leaf.instance, poseAlong(X_WF, path, votes.data())});
    };
    // Combination `index` (< total) of the mixed-radix enumeration, last edge fastest.
    auto decode = [&](unsigned long long index) -> const PredictionPath& {
      std::size_t p = 0;
      while (index >= static_cast<unsigned long long>(lp.counts[p])) {
        index -= static_cast<unsigned long long>(lp.counts[p]);
        ++p;
      }
      const PredictionPath& path = lp.paths[p];
      votes.resize(path.edges.size());
      for (std::size_t k = path.edges.size(); k-- > 0;) {
        const auto radix = static_cast<unsigned long long>(votesOn(path.edges[k]));
        votes[k] = static_cast<int>(index % radix);
        index /= radix;
      }
      return path;
    };

    const auto cap = static_cast<unsigned long long>(params_.max_poses);
    if (total <= static_cast<double>(cap)) {
      for (unsigned long long i = 0; i < static_cast<unsigned long long>(total); ++i)
        emit(decode(i));
    } else if (total <= 4.0 * static_cast<double>(cap)) {
      // Few more than the cap: partial Fisher-Yates over all indices.
      std::vector<unsigned long long> indices(static_cast<std::size_t>(total));
      std::iota(indices.begin(), indices.end(), 0ULL);
      for (std::size_t i = 0; i < cap; ++i) {
        const std::size_t j = i + uniformIndex(rng, indices.size() - i);  // in [i, size)
        std::swap(indices[i], indices[j]);
        emit(decode(indices[i]));
      }
    } else {
      // Far more than the cap (the count may exceed 64 bits): draw a path with probability
      // proportional to its count, then a vote per edge uniformly, and reject repeats. Uniform
      // over the combinations, without replacement.
      std::set<std::vector<int>> drawn;
      while (drawn.size() < cap) {
        const std::size_t p = discreteIndex(rng, lp.counts);
        const PredictionPath& path = lp.paths[p];
        std::vector<int> key(path.edges.size() + 1);
        key[0] = static_cast<int>(p);
        for (std::size_t k = 0; k < path.edges.size(); ++k)
          key[k + 1] = uniformInt(rng, 0, votesOn(path.edges[k]) - 1);
        if (!drawn.insert(key).second) continue;
        votes.assign(key.begin() + 1, key.end());
        emit(path);
      }
    }
  }
  return cloud;
}

}  // namespace asr::ism
