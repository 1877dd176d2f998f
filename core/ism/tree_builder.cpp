#include "core/ism/tree_builder.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/ism/ism_learner.h"
#include "core/ism/relation_heuristic.h"

namespace asr::ism {
namespace {

void checkDemonstration(const Demonstration& demo) {
  if (demo.tracks.empty())
    throw std::invalid_argument("learnSceneModel '" + demo.scene_name + "': no tracks");
  const std::size_t length = demo.tracks.front().poses.size();
  if (length == 0)
    throw std::invalid_argument("learnSceneModel '" + demo.scene_name + "': no time steps");
  for (std::size_t i = 0; i < demo.tracks.size(); ++i) {
    const Track& t = demo.tracks[i];
    if (t.poses.size() != length)
      throw std::invalid_argument("learnSceneModel '" + demo.scene_name + "': track " +
                                  std::to_string(i) + " has " + std::to_string(t.poses.size()) +
                                  " time steps, track 0 has " + std::to_string(length));
    for (std::size_t j = 0; j < i; ++j)
      if (demo.tracks[j].type == t.type && demo.tracks[j].instance == t.instance)
        throw std::invalid_argument("learnSceneModel '" + demo.scene_name + "': tracks " +
                                    std::to_string(j) + " and " + std::to_string(i) +
                                    " are the same object");
  }
}

// Orders the ISMs breadth first from the root (children in member order) and sets parent,
// children, heights and the child indices of the members. `isms` uses creation indices.
IsmTree arrangeTree(const std::string& scene, std::vector<Ism> isms, int root) {
  std::vector<int> order{root};
  std::vector<int> new_index(isms.size(), -1);
  new_index[root] = 0;
  for (std::size_t k = 0; k < order.size(); ++k)
    for (const IsmMember& m : isms[order[k]].members)
      if (m.isChildIsm()) {
        new_index[m.child_ism] = static_cast<int>(order.size());
        order.push_back(m.child_ism);
      }

  IsmTree tree;
  tree.scene_name = scene;
  tree.root = 0;
  tree.isms.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) tree.isms[k] = std::move(isms[order[k]]);
  for (std::size_t k = 0; k < tree.isms.size(); ++k) {
    Ism& ism = tree.isms[k];
    for (IsmMember& m : ism.members) {
      if (!m.isChildIsm()) continue;
      m.child_ism = new_index[m.child_ism];
      Ism& child = tree.isms[m.child_ism];
      child.parent = static_cast<int>(k);
      child.height = ism.height + 1;
      ism.children.push_back(m.child_ism);
      tree.max_height = std::max(tree.max_height, child.height);
    }
  }
  return tree;
}

}  // namespace

void LearningParams::validate() const {
  if (!(static_break_ratio >= 0.0 && static_break_ratio <= 1.0))
    throw std::invalid_argument("LearningParams: static_break_ratio must be in [0, 1], is " +
                                std::to_string(static_break_ratio));
  if (!(together_ratio >= 0.0 && together_ratio <= 1.0))
    throw std::invalid_argument("LearningParams: together_ratio must be in [0, 1], is " +
                                std::to_string(together_ratio));
  if (!(max_angle_deviation > 0.0 && max_angle_deviation <= M_PI))
    throw std::invalid_argument("LearningParams: max_angle_deviation must be in (0, pi] rad, is " +
                                std::to_string(max_angle_deviation));
}

IsmTree learnSceneModel(const Demonstration& demo, const LearningParams& params) {
  params.validate();
  checkDemonstration(demo);

  std::vector<MemberTrack> tracks;
  for (const Track& t : demo.tracks) tracks.push_back({{t.type, t.instance}, -1, t.poses, 1});

  std::vector<Ism> isms;  // in creation order; member child_ism values index this vector
  if (params.mode == LearningParams::Tree) {
    const DirectionRelationParams heuristic{params.static_break_ratio, params.together_ratio,
                                            params.max_angle_deviation};
    // A cluster of two never holds all of more than two tracks, the third stop rule.
    while (tracks.size() > 2) {
      const auto cluster = findDirectionRelation(tracks, heuristic);
      if (!cluster || !(cluster->confidence > kClusterAcceptanceConfidence)) break;
      const std::string name = demo.scene_name + "_sub" + std::to_string(isms.size());
      LearntIsm sub = learnIsm(name, {tracks[cluster->first], tracks[cluster->second]});
      MemberTrack replacement{{},
                              static_cast<int>(isms.size()),
                              std::move(sub.reference_track),
                              static_cast<int>(std::lround(sub.ism.expected_max_weight))};
      isms.push_back(std::move(sub.ism));
      tracks[cluster->first] = std::move(replacement);
      tracks.erase(tracks.begin() + cluster->second);
    }
  }
  LearntIsm root = learnIsm(demo.scene_name, tracks);
  isms.push_back(std::move(root.ism));
  const int root_index = static_cast<int>(isms.size()) - 1;
  return arrangeTree(demo.scene_name, std::move(isms), root_index);
}

int addSceneModel(SceneModelSet& models, IsmTree tree) {
  for (const IsmTree& s : models.scenes)
    if (s.scene_name == tree.scene_name)
      throw std::invalid_argument("addSceneModel: a scene named '" + tree.scene_name +
                                  "' exists already");
  const int types = static_cast<int>(models.type_names.size());
  const int instances = static_cast<int>(models.instance_ids.size());
  for (const Ism& ism : tree.isms)
    for (const IsmMember& m : ism.members) {
      if (m.isChildIsm()) continue;
      if (m.object.type < 0 || m.object.type >= types || m.object.instance < 0 ||
          m.object.instance >= instances)
        throw std::invalid_argument("addSceneModel '" + tree.scene_name + "': ISM '" + ism.name +
                                    "' has a member whose ids are not in the name tables");
    }
  models.scenes.push_back(std::move(tree));
  return static_cast<int>(models.scenes.size()) - 1;
}

}  // namespace asr::ism
