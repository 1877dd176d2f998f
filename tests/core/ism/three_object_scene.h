#pragma once
// Test helper: a scene of one ISM over three objects A (the reference), B and C, learnt from a
// demonstration of `steps` time steps in which object o stands at pose(o, t).

#include <functional>

#include "core/ism/ism_model.h"

namespace asr::ism {

inline SceneModelSet threeObjectModel(int steps, const std::function<Pose3(int, int)>& pose) {
  SceneModelSet models;
  models.type_names = {"A", "B", "C"};
  models.instance_ids = {"0"};
  IsmTree tree;
  tree.scene_name = "abc";
  Ism ism;
  ism.name = "abc";
  ism.expected_max_weight = 3;
  ism.reference_member = 0;
  for (int object = 0; object < 3; ++object) {
    IsmMember m;
    m.object = {object, 0};
    m.vote_begin = static_cast<int>(ism.votes.size());
    m.vote_count = steps;
    for (int t = 0; t < steps; ++t) ism.votes.push_back(makeVote(pose(object, t), pose(0, t), t));
    ism.members.push_back(m);
  }
  tree.isms.push_back(ism);
  models.scenes.push_back(tree);
  return models;
}

}  // namespace asr::ism
