#pragma once
// Exhaustive pose prediction after the paper's prediction algorithm ([2], Sec. IV-C;
// "PaperPredictionNonNormalized", docs/original-system.md, Pose prediction): every combination of
// votes along every path from the root to a missing object, with a cap on the number of poses per
// object.

#include "core/ism/pose_predictor.h"

namespace asr::ism {

struct ExhaustiveParams {
  // Most poses per missing object (> 0). The uncapped count is the product of the vote counts
  // along each path, summed over the paths (up to 97,020 for one object in the original).
  int max_poses = 10000;
};

class ExhaustivePredictor : public PosePredictor {
 public:
  // All paths root -> ... -> leaf of every leaf object (an object may occur in several ISMs),
  // depth first in member order. An edge into the ISM's own reference member holds only
  // self-votes, so only its first vote is used (as the original's shortcut does).
  // Throws std::invalid_argument for max_poses <= 0 (and as PosePredictor).
  ExhaustivePredictor(const SceneModelSet& models, int scene, const ExhaustiveParams& params);

  // Per missing object: all combinations (paths in order, the last edge's vote varying fastest)
  // when there are at most max_poses; otherwise max_poses distinct combinations drawn uniformly
  // without replacement with `rng`, in the order drawn. No randomness below the cap.
  std::vector<PredictedPose> predict(const Pose3& X_WF, const std::vector<ObjectKey>& found,
                                     std::mt19937_64& rng) const override;
  using PosePredictor::predict;

  // Number of combinations for a leaf object (index into leafObjects()), as a double.
  double combinationCount(int leaf) const;

 private:
  struct LeafPaths {
    ObjectKey leaf;
    std::vector<PredictionPath> paths;
    std::vector<double> counts;  // combinations per path
  };
  int votesOn(int edge) const;  // votes used on an edge (1 for a reference edge)
  void collectPaths(int ism, std::vector<int>& above);

  ExhaustiveParams params_;
  std::vector<LeafPaths> leaf_paths_;  // in the order of leafObjects()
};

}  // namespace asr::ism
