#pragma once
// The data model of hierarchical Implicit Shape Models (paper Sec. IV-A, IV-B): votes, ISMs,
// trees of ISMs, sets of scene models, and the demonstrations they are learnt from. Plain value
// structs with integer ids; names live once in the name tables of SceneModelSet.
//
// Object identity: an object instance is the pair (type id, instance id). Type ids index
// SceneModelSet::type_names (e.g. "Cup", "marker_3"), instance ids index
// SceneModelSet::instance_ids (the recorded observedId string, e.g. "011021054100").

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose.h"

namespace asr::ism {

// An object instance: (type id, instance id), both indices into the name tables of the model set.
struct ObjectKey {
  int type = -1;
  int instance = -1;
  friend bool operator==(const ObjectKey&, const ObjectKey&) = default;
};

// One observed object: what recognition takes as input.
struct Observation {
  int type = -1;                   // index into SceneModelSet::type_names
  int instance = -1;               // index into SceneModelSet::instance_ids
  Pose3 X_WO = Pose3::Identity();  // object pose in the world (metres)
  double weight = 1.0;             // weight in the confidence sum; 1 for a real object
};

// One vote: the relation between a member object o and the ISM's reference F at one time step of
// the demonstration, in the original's polar encoding (docs/original-system.md, ISM votes).
// x̂ is the unit X axis; FromTwoVectors(a, b) is the shortest-arc rotation taking a to b.
struct Vote {
  double radius = 0.0;  // |p_F - p_o| (metres)
  // FromTwoVectors(x̂, R_o^-1 (p_F - p_o)): direction from o to F in the frame of o.
  Eigen::Quaterniond objectToRefQuat = Eigen::Quaterniond::Identity();
  // q_o^-1 q_F: orientation of F relative to o (rotation part of T_oF).
  Eigen::Quaterniond objectToRefPoseQuat = Eigen::Quaterniond::Identity();
  // FromTwoVectors(x̂, R_F^-1 (p_o - p_F)): direction from F to o in the frame of F.
  Eigen::Quaterniond refToObjectQuat = Eigen::Quaterniond::Identity();
  // q_F^-1 q_o: orientation of o relative to F (rotation part of T_Fo).
  Eigen::Quaterniond refToObjectPoseQuat = Eigen::Quaterniond::Identity();
  int trackIndex = 0;  // time step t of the demonstration (0-based) this vote was learnt from
};

// Learning (Sec. IV-A: T_oF(t) and T_Fo(t) from the absolute poses at time t): the vote of an
// object at X_WO towards a reference at X_WF. Radius-0 rule: when the two positions coincide
// (distance below 1e-12 m) the direction is undefined; the radius is then 0 and both direction
// quaternions are the identity, so voteReference and backProject return the exact position. The
// arguments are never modified (the original shifted the caller's pose by 1e-7 m instead).
Vote makeVote(const Pose3& X_WO, const Pose3& X_WF, int trackIndex = 0);

// Recognition (Sec. IV-A: T_F = T * T_oF): the reference pose an object at X_WO votes for,
// p_F = p_o + R(q_o objectToRefQuat) x̂ radius, q_F = q_o objectToRefPoseQuat.
Pose3 voteReference(const Pose3& X_WO, const Vote& vote);

// Back-projection and pose prediction (Sec. IV-C: T_P = T_F * T_Fo): the object pose a reference
// at X_WF expects, p_o = p_F + R(q_F refToObjectQuat) x̂ radius, q_o = q_F refToObjectPoseQuat.
Pose3 backProject(const Pose3& X_WF, const Vote& vote);

// One member (voter) of an ISM: either a real object (type, instance) or a child ISM of the same
// tree, whose recognition results vote in this ISM like objects (Sec. IV-B).
struct IsmMember {
  ObjectKey object;    // the voting object; {-1, -1} for a child-ISM member
  int child_ism = -1;  // index into IsmTree::isms of the child ISM; -1 for an object member
  int vote_begin = 0;  // first vote of this member in Ism::votes
  int vote_count = 0;  // number of votes (one per demonstration time step)

  bool isChildIsm() const { return child_ism >= 0; }
};

// One ISM: a star of relations from its members towards its reference member (Sec. IV-A).
struct Ism {
  std::string name;                // e.g. "gedeck" (root) or "gedeck_sub0"
  std::vector<IsmMember> members;  // in a fixed order; a member's index is its key in recognition
  std::vector<Vote> votes;         // all votes, member by member, contiguous (see IsmMember)
  int reference_member = -1;       // index into members of the reference object o_F
  double expected_max_weight =
      0;                      // W: number of leaf objects below this ISM (confidence denominator)
  int parent = -1;            // index into IsmTree::isms of the parent; -1 for the root
  std::vector<int> children;  // indices into IsmTree::isms of the child ISMs
  int height = 0;             // depth below the root (root 0); recognition runs deepest first
};

// A hierarchical ISM (tree of ISMs, Sec. IV-B) for one scene. isms[root] is the root ISM.
struct IsmTree {
  std::string scene_name;  // the scene (= root ISM name)
  std::vector<Ism> isms;
  int root = 0;        // index into isms of the root
  int max_height = 0;  // the largest Ism::height in the tree
};

// The index of `name` in `table`, appended when absent.
int internName(std::vector<std::string>& table, const std::string& name);

// The index of `name` in `table`, or -1 when absent.
int findName(const std::vector<std::string>& table, const std::string& name);

// The trajectory of one object instance over the time steps of a demonstration.
struct Track {
  int type = -1;      // index into the type name table the demonstration was loaded with
  int instance = -1;  // index into the instance id table
  std::vector<std::optional<Pose3>>
      poses;  // X_WO per time step; nullopt where the object is absent
};

// One demonstration of a scene: all tracks share the same time steps.
struct Demonstration {
  std::string scene_name;
  std::vector<Track> tracks;

  // Number of time steps (0 without tracks).
  int length() const { return tracks.empty() ? 0 : static_cast<int>(tracks.front().poses.size()); }
};

// Several scene models recognised together, with the name tables their ids refer to.
struct SceneModelSet {
  std::vector<std::string> type_names;    // object type names; index = type id
  std::vector<std::string> instance_ids;  // object instance id strings; index = instance id
  std::vector<IsmTree> scenes;
  // What the scenes were learnt from, one per scene in scene order, when the set was learnt
  // (empty for models read from a file): where their objects stood, in the world frame.
  std::vector<Demonstration> demonstrations;
};

}  // namespace asr::ism
