#pragma once
// Learning one ISM from the tracks of its members (paper Sec. IV-A; docs/original-system.md, ISM
// votes): the choice of the reference member, one vote per (member, time step) and the reference
// track that stands in for the ISM in its parent.

#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose.h"
#include "core/ism/ism_model.h"

namespace asr::ism {

// Poses of one track per time step; nullopt where it is absent.
using PoseSequence = std::vector<std::optional<Pose3>>;

// A track that can become a member of an ISM: a real object's trajectory or the reference track
// of an already learnt child ISM.
struct MemberTrack {
  ObjectKey object;    // the object; {-1, -1} for a child ISM
  int child_ism = -1;  // the child ISM (an index chosen by the caller); -1 for an object
  PoseSequence poses;  // X_WO per time step
  int leaf_count = 1;  // leaf objects this track stands for: 1 for an object, W of a child ISM
};

// Number of time steps in which the track is present.
int presentCount(const PoseSequence& poses);

// Sum of position distances (m) between consecutive present poses.
double summedMovement(const PoseSequence& poses);

// The reference rule (docs/original-system.md, ISM reference choice): the member with the highest
// fraction of time steps in which it is present; ties go to the smaller summed movement (equal
// within 1e-9 m, so that tracks moving in lockstep tie despite rounding), further ties to the first
// in member order. Throws std::invalid_argument for no members or members of different lengths.
int chooseReference(const std::vector<MemberTrack>& members);

struct LearntIsm {
  Ism ism;                       // members in the given order; parent, children, height unset
  PoseSequence reference_track;  // the reference pose per time step, as the parent sees it
};

// Learns the ISM `name` from its members (all of equal length). Every member (the reference
// included: its self-vote) gets makeVote(X_WO(t), X_WF(t), t) for every time step t in which
// both it and the reference are present. Time steps without the reference are skipped for this
// ISM and are absent in its reference track: unlike the original there is no fallback to the
// pose of some other object. W = sum of the members' leaf_count. A child-ISM member keeps
// MemberTrack::child_ism as IsmMember::child_ism. Throws std::invalid_argument when a member is
// never present together with the reference.
LearntIsm learnIsm(const std::string& name, const std::vector<MemberTrack>& members);

}  // namespace asr::ism
