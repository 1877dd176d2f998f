#include "core/ism/pose_predictor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace asr::ism {
namespace {

Pose3 relativeFromVote(const Vote& v) {
  Pose3 T_Fo = Pose3::Identity();
  T_Fo.linear() = v.refToObjectPoseQuat.normalized().toRotationMatrix();
  T_Fo.translation() = v.refToObjectQuat.normalized() * (Eigen::Vector3d::UnitX() * v.radius);
  return T_Fo;
}

}  // namespace

PosePredictor::PosePredictor(const SceneModelSet& models, int scene) : scene_(scene) {
  if (scene < 0 || scene >= static_cast<int>(models.scenes.size()))
    throw std::invalid_argument("PosePredictor: scene index " + std::to_string(scene) +
                                " out of range (" + std::to_string(models.scenes.size()) +
                                " scenes)");
  tree_ = &models.scenes[scene];
  const IsmTree& t = *tree_;
  if (t.root < 0 || t.root >= static_cast<int>(t.isms.size()))
    throw std::invalid_argument("PosePredictor: scene '" + t.scene_name + "' has no root ISM");
  for (const Ism& ism : t.isms)
    for (const IsmMember& m : ism.members)
      if (m.vote_count <= 0 || m.vote_begin < 0 ||
          m.vote_begin + m.vote_count > static_cast<int>(ism.votes.size()))
        throw std::invalid_argument("PosePredictor: ISM '" + ism.name +
                                    "' has a member without valid votes");

  // Leaves in breadth-first order of discovery.
  std::vector<int> queue{t.root};
  for (std::size_t k = 0; k < queue.size(); ++k)
    for (const IsmMember& m : t.isms[queue[k]].members) {
      if (m.isChildIsm()) {
        queue.push_back(m.child_ism);
      } else if (std::find(leaves_.begin(), leaves_.end(), m.object) == leaves_.end()) {
        leaves_.push_back(m.object);
      }
    }
}

int PosePredictor::edgeOf(int ism, int member) {
  for (std::size_t e = 0; e < edges_.size(); ++e)
    if (edges_[e].ism == ism && edges_[e].member == member) return static_cast<int>(e);
  const Ism& i = tree_->isms[ism];
  const IsmMember& m = i.members[member];
  PredictionEdge edge;
  edge.ism = ism;
  edge.member = member;
  edge.reference = member == i.reference_member;
  edge.T_Fo.reserve(m.vote_count);
  for (int v = m.vote_begin; v < m.vote_begin + m.vote_count; ++v)
    edge.T_Fo.push_back(relativeFromVote(i.votes[v]));
  edges_.push_back(std::move(edge));
  return static_cast<int>(edges_.size()) - 1;
}

bool PosePredictor::isFound(const ObjectKey& leaf, const std::vector<ObjectKey>& found) const {
  return std::find(found.begin(), found.end(), leaf) != found.end();
}

Pose3 PosePredictor::poseAlong(const Pose3& X_WF, const PredictionPath& path,
                               const int* vote_indices) const {
  Pose3 X = X_WF;
  for (std::size_t k = 0; k < path.edges.size(); ++k)
    X = X * edges_[path.edges[k]].T_Fo[vote_indices[k]];
  return X;
}

std::vector<PredictedPose> PosePredictor::predict(const SceneInstance& instance,
                                                  std::mt19937_64& rng) const {
  if (instance.scene != scene_)
    throw std::invalid_argument("PosePredictor::predict: the instance is of scene " +
                                std::to_string(instance.scene) + ", the predictor of scene " +
                                std::to_string(scene_));
  std::vector<ObjectKey> found;
  found.reserve(instance.matched.size());
  for (const Observation& o : instance.matched) found.push_back({o.type, o.instance});
  return predict(instance.X_WF, found, rng);
}

int originalPoseCount(const SceneModelSet& models, double percentage, double factor) {
  if (!(percentage > 0.0) || !(factor > 0.0))
    throw std::invalid_argument("originalPoseCount: percentage and factor must be > 0");
  double sum = 0.0;
  int count = 0;
  for (const IsmTree& tree : models.scenes)
    for (const Ism& ism : tree.isms) {
      const IsmMember* first = nullptr;
      std::pair<std::string, std::string> first_key;
      for (const IsmMember& m : ism.members) {
        std::pair<std::string, std::string> key =
            m.isChildIsm() ? std::make_pair(tree.isms[m.child_ism].name, std::string())
                           : std::make_pair(models.type_names.at(m.object.type),
                                            models.instance_ids.at(m.object.instance));
        if (!first || key < first_key) {
          first = &m;
          first_key = std::move(key);
        }
      }
      if (!first) continue;
      sum += first->vote_count;
      ++count;
    }
  if (count == 0) throw std::invalid_argument("originalPoseCount: no ISMs");
  return static_cast<int>(std::ceil(percentage * (sum / count) * factor));
}

}  // namespace asr::ism
