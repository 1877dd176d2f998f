#include "core/ism/compiled_model.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace asr::ism::detail {
namespace {

// A self-vote has a radius below this (metres) and an identity relative orientation.
constexpr double kSelfVoteRadius = 1e-5;

bool isSelfVote(const Vote& v) {
  return v.radius < kSelfVoteRadius &&
         nearlyEqual(v.objectToRefPoseQuat.normalized(), Eigen::Quaterniond::Identity());
}

CompiledIsm compileIsm(const SceneModelSet& models, const IsmTree& tree, int index) {
  const Ism& ism = tree.isms[index];
  const auto where = "Recognizer: ISM '" + ism.name + "' of scene '" + tree.scene_name + "'";
  if (!(ism.expected_max_weight > 0)) {
    throw std::invalid_argument(where + " has expected_max_weight " +
                                std::to_string(ism.expected_max_weight) + ", must be > 0");
  }
  CompiledIsm out;
  out.W = ism.expected_max_weight;
  out.parent = ism.parent;
  out.height = ism.height;

  // Bins try origins grouped by voter (type name, instance string) in lexicographic order, as the
  // original's std::map keyed by these strings does; a child ISM votes as (its name, "").
  std::vector<std::pair<std::string, std::string>> names;
  for (const IsmMember& m : ism.members) {
    CompiledMember c;
    c.key = m.object;
    c.child = m.child_ism;
    c.vote_begin = m.vote_begin;
    c.vote_count = m.vote_count;
    if (m.vote_begin < 0 || m.vote_count < 0 ||
        m.vote_begin + m.vote_count > static_cast<int>(ism.votes.size())) {
      throw std::invalid_argument(where + " has a member whose votes lie outside Ism::votes");
    }
    if (m.isChildIsm()) {
      if (m.child_ism >= static_cast<int>(tree.isms.size())) {
        throw std::invalid_argument(where + " has a child index out of range");
      }
      names.emplace_back(tree.isms[m.child_ism].name, "");
    } else {
      if (m.object.type < 0 || m.object.type >= static_cast<int>(models.type_names.size()) ||
          m.object.instance < 0 ||
          m.object.instance >= static_cast<int>(models.instance_ids.size())) {
        throw std::invalid_argument(where + " has a member with an unknown type or instance id");
      }
      names.emplace_back(models.type_names[m.object.type], models.instance_ids[m.object.instance]);
    }
    out.members.push_back(c);
  }
  std::vector<int> order(out.members.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return names[a] < names[b]; });
  for (int r = 0; r < static_cast<int>(order.size()); ++r) out.members[order[r]].rank = r;

  out.votes.reserve(ism.votes.size());
  for (const Vote& v : ism.votes) {
    CompiledVote c;
    c.d_OF = v.objectToRefQuat.normalized() * Eigen::Vector3d::UnitX() * v.radius;
    c.q_OF = v.objectToRefPoseQuat.normalized();
    c.d_FO = v.refToObjectQuat.normalized() * Eigen::Vector3d::UnitX() * v.radius;
    c.q_FO = v.refToObjectPoseQuat.normalized();
    c.rho_FO = c.d_FO.norm();
    c.self_vote = false;
    out.votes.push_back(c);
  }
  if (ism.reference_member >= 0 && ism.reference_member < static_cast<int>(ism.members.size())) {
    const IsmMember& ref = ism.members[ism.reference_member];
    for (int k = ref.vote_begin; k < ref.vote_begin + ref.vote_count; ++k) {
      out.votes[k].self_vote = isSelfVote(ism.votes[k]);
    }
  }
  return out;
}

}  // namespace

CompiledTree compileTree(const SceneModelSet& models, const IsmTree& tree) {
  const int n = static_cast<int>(tree.isms.size());
  if (tree.root < 0 || tree.root >= n) {
    throw std::invalid_argument("Recognizer: scene '" + tree.scene_name + "' has no root ISM");
  }
  CompiledTree out;
  out.root = tree.root;
  int max_height = 0;
  for (int i = 0; i < n; ++i) {
    out.isms.push_back(compileIsm(models, tree, i));
    max_height = std::max(max_height, tree.isms[i].height);
  }
  out.isms_at_height.resize(max_height + 1);
  for (int i = 0; i < n; ++i) {
    const Ism& ism = tree.isms[i];
    if (ism.height < 0) {
      throw std::invalid_argument("Recognizer: ISM '" + ism.name + "' has a negative height");
    }
    out.isms_at_height[ism.height].push_back(i);
    for (int m = 0; m < static_cast<int>(ism.members.size()); ++m) {
      const IsmMember& member = ism.members[m];
      if (member.isChildIsm()) {
        CompiledIsm& child = out.isms[member.child_ism];
        if (child.parent_member >= 0 || tree.isms[member.child_ism].parent != i ||
            tree.isms[member.child_ism].height != ism.height + 1) {
          throw std::invalid_argument("Recognizer: ISM '" + tree.isms[member.child_ism].name +
                                      "' is not a proper child of '" + ism.name + "'");
        }
        child.parent_member = m;
      } else if (std::find(out.leaves.begin(), out.leaves.end(), member.object) ==
                 out.leaves.end()) {
        out.leaves.push_back(member.object);
      }
    }
  }
  return out;
}

}  // namespace asr::ism::detail
