#pragma once
// ShortestPath pose prediction, the original system's default (docs/original-system.md, Pose
// prediction): each missing object is predicted along one path from the root down to it, drawing
// one vote per edge.

#include "core/ism/pose_predictor.h"

namespace asr::ism {

struct ShortestPathParams {
  // Poses per missing object (> 0). The original draws ceil(p * average_votes * factor) for
  // every object (originalPoseCount); ASR calls it with p = 1/20 per recognition result.
  int poses_per_object = 100;
};

class ShortestPathPredictor : public PosePredictor {
 public:
  // The path of each leaf object is a shortest one (fewest edges) from the root, found breadth
  // first: ISMs level by level in member order, the first path reaching the object at the
  // smallest depth wins (the original's depth-first walk does not always find the shortest).
  // Throws std::invalid_argument for poses_per_object <= 0 (and as PosePredictor).
  ShortestPathPredictor(const SceneModelSet& models, int scene, const ShortestPathParams& params);

  // poses_per_object poses per missing object. Each pose draws one vote per edge uniformly and
  // independently (uniformInt of core/common/random.h on `rng`, in edge order), so relative poses
  // of different demonstration time steps are combined as in the original. Same rng state ->
  // same cloud, on every platform.
  std::vector<PredictedPose> predict(const Pose3& X_WF, const std::vector<ObjectKey>& found,
                                     std::mt19937_64& rng) const override;
  using PosePredictor::predict;

  // The path of each leaf object, in the order of leafObjects().
  const std::vector<PredictionPath>& paths() const { return paths_; }

 private:
  ShortestPathParams params_;
  std::vector<PredictionPath> paths_;
};

}  // namespace asr::ism
