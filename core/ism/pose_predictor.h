#pragma once
// Prediction of the poses of missing objects from a recognised scene instance with the same
// tree of ISMs (paper Sec. IV-C: T_P = T_F * T_Fo, chained over the levels of the tree;
// docs/original-system.md, Pose prediction). The predictors differ in which paths and which votes
// they combine.

#include <random>
#include <vector>

#include "core/geometry/pose.h"
#include "core/ism/ism_model.h"
#include "core/ism/recognizer.h"

namespace asr::ism {

// One predicted pose of a missing object: a point of the predicted cloud.
struct PredictedPose {
  int type = -1;      // index into SceneModelSet::type_names
  int instance = -1;  // index into SceneModelSet::instance_ids
  Pose3 X_WO = Pose3::Identity();
};

// The relative poses T_Fo of one member's votes in one ISM (one edge of a path from the root
// down to an object), precomputed once: translation R(refToObjectQuat) x̂ radius, rotation
// refToObjectPoseQuat. X_WF * T_Fo equals backProject(X_WF, vote).
struct PredictionEdge {
  int ism = -1;
  int member = -1;
  bool reference = false;   // the member is the ISM's reference: its votes are self-votes
  std::vector<Pose3> T_Fo;  // one per vote, in vote order
};

// A path root -> ... -> leaf object: indices into the predictor's edges, root edge first.
struct PredictionPath {
  ObjectKey leaf;
  std::vector<int> edges;
};

// Common base: the tree's edges and the leaf objects. Immutable after construction.
class PosePredictor {
 public:
  // Precomputes the edges of scene `scene` of `models`; `models` is only read during the
  // construction (of the derived predictor), nothing refers to it afterwards. Throws
  // std::invalid_argument for a bad scene index or a tree whose members have no votes.
  PosePredictor(const SceneModelSet& models, int scene);
  virtual ~PosePredictor() = default;

  // The predicted cloud for the scene reference at X_WF: poses of every leaf object of the tree
  // that is not in `found`, object by object in the order of leafObjects().
  virtual std::vector<PredictedPose> predict(const Pose3& X_WF, const std::vector<ObjectKey>& found,
                                             std::mt19937_64& rng) const = 0;

  // The cloud for a recognised instance of this scene: its reference pose, found = its matched
  // objects. Throws std::invalid_argument if the instance belongs to another scene.
  std::vector<PredictedPose> predict(const SceneInstance& instance, std::mt19937_64& rng) const;

  int scene() const { return scene_; }
  // Distinct leaf objects of the tree, in breadth-first order of discovery from the root.
  const std::vector<ObjectKey>& leafObjects() const { return leaves_; }
  const std::vector<PredictionEdge>& edges() const { return edges_; }
  // The pose X_WF * T_Fo(e0, v0) * T_Fo(e1, v1) * ... for one vote index per edge of `path`.
  Pose3 poseAlong(const Pose3& X_WF, const PredictionPath& path, const int* vote_indices) const;

 protected:
  // The edge of member `member` of ISM `ism` (created on first use).
  int edgeOf(int ism, int member);
  bool isFound(const ObjectKey& leaf, const std::vector<ObjectKey>& found) const;

  // The tree; valid only during construction.
  const IsmTree& tree() const { return *tree_; }

 private:
  const IsmTree* tree_;
  int scene_;
  std::vector<ObjectKey> leaves_;
  std::vector<PredictionEdge> edges_;
};

// The original's sample count of ShortestPath (docs/original-system.md, Pose prediction): ceil(p *
// average_votes * factor), with average_votes the mean over all ISMs of all scenes of the vote
// count of their lexicographically first (type name, instance id) member (child ISMs: their name
// and id ''). Throws std::invalid_argument for an empty model set or p, factor <= 0.
int originalPoseCount(const SceneModelSet& models, double percentage, double factor);

}  // namespace asr::ism
