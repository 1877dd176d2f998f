#include "core/ism/ism_learner.h"

#include <cmath>
#include <stdexcept>

namespace asr::ism {
namespace {

// Summed movements closer than this (metres) count as equal in the reference rule.
constexpr double kMovementTieTol = 1e-9;

std::string describe(const MemberTrack& m, std::size_t index) {
  if (m.child_ism >= 0)
    return "member " + std::to_string(index) + " (child ISM " + std::to_string(m.child_ism) + ")";
  return "member " + std::to_string(index) + " (type " + std::to_string(m.object.type) +
         ", instance " + std::to_string(m.object.instance) + ")";
}

}  // namespace

int presentCount(const PoseSequence& poses) {
  int n = 0;
  for (const auto& p : poses) n += p.has_value();
  return n;
}

double summedMovement(const PoseSequence& poses) {
  double sum = 0.0;
  const Pose3* previous = nullptr;
  for (const auto& p : poses) {
    if (!p) continue;
    if (previous) sum += (p->translation() - previous->translation()).norm();
    previous = &*p;
  }
  return sum;
}

int chooseReference(const std::vector<MemberTrack>& members) {
  if (members.empty()) throw std::invalid_argument("chooseReference: no members");
  const std::size_t length = members.front().poses.size();
  int best = -1;
  int best_present = 0;
  double best_movement = 0.0;
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (members[i].poses.size() != length)
      throw std::invalid_argument("chooseReference: " + describe(members[i], i) + " has " +
                                  std::to_string(members[i].poses.size()) +
                                  " time steps, member 0 has " + std::to_string(length));
    // Equal lengths: the highest presence fraction is the highest present count.
    const int present = presentCount(members[i].poses);
    const double movement = summedMovement(members[i].poses);
    const bool better = best < 0 || present > best_present ||
                        (present == best_present && movement < best_movement - kMovementTieTol);
    if (better) {
      best = static_cast<int>(i);
      best_present = present;
      best_movement = movement;
    }
  }
  return best;
}

LearntIsm learnIsm(const std::string& name, const std::vector<MemberTrack>& members) {
  const int ref = chooseReference(members);
  const PoseSequence& ref_poses = members[ref].poses;

  LearntIsm out;
  Ism& ism = out.ism;
  ism.name = name;
  ism.reference_member = ref;
  double W = 0.0;
  for (std::size_t i = 0; i < members.size(); ++i) {
    const MemberTrack& m = members[i];
    IsmMember member;
    member.object = m.child_ism >= 0 ? ObjectKey{} : m.object;
    member.child_ism = m.child_ism;
    member.vote_begin = static_cast<int>(ism.votes.size());
    for (std::size_t t = 0; t < ref_poses.size(); ++t) {
      if (!ref_poses[t] || !m.poses[t]) continue;
      ism.votes.push_back(makeVote(*m.poses[t], *ref_poses[t], static_cast<int>(t)));
    }
    member.vote_count = static_cast<int>(ism.votes.size()) - member.vote_begin;
    if (member.vote_count == 0)
      throw std::invalid_argument("learnIsm '" + name + "': " + describe(m, i) +
                                  " is never present together with the reference " +
                                  describe(members[ref], ref));
    ism.members.push_back(member);
    W += m.leaf_count;
  }
  ism.expected_max_weight = W;
  out.reference_track = ref_poses;
  return out;
}

}  // namespace asr::ism
