#pragma once
// A scene model compiled for recognition: each ISM's votes with their polar encoding expanded
// into offsets, its members with the rank in which bins try them as origins (the original's
// order), and the tree's levels. Built once per Recognizer; internal to the recogniser.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/ism/ism_model.h"

namespace asr::ism::detail {

// Poses are equal when every position coordinate and quaternion component differs by less than
// this (the original's GeometryHelper tolerance, no sign canonicalisation).
inline constexpr double kPoseEqualTol = 1e-5;

inline bool nearlyEqual(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return ((a - b).array().abs() < kPoseEqualTol).all();
}

inline bool nearlyEqual(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return ((a.coeffs() - b.coeffs()).array().abs() < kPoseEqualTol).all();
}

// A vote with its polar encoding expanded into offsets, precomputed once per model.
struct CompiledVote {
  Eigen::Vector3d d_OF;     // position of F in the frame of o: R(objectToRefQuat) x̂ radius
  Eigen::Quaterniond q_OF;  // objectToRefPoseQuat
  Eigen::Vector3d d_FO;     // position of o in the frame of F: R(refToObjectQuat) x̂ radius
  Eigen::Quaterniond q_FO;  // refToObjectPoseQuat
  double rho_FO = 0;        // |d_FO|, the vote radius as the culling bounds use it
  bool self_vote = false;   // a vote of the reference object on its own pose
};

struct CompiledMember {
  ObjectKey key;   // object member; {-1, -1} for a child ISM
  int child = -1;  // child ISM index in the tree
  int vote_begin = 0;
  int vote_count = 0;
  int rank = 0;  // position in the order in which a bin tries origins
};

struct CompiledIsm {
  std::vector<CompiledMember> members;
  std::vector<CompiledVote> votes;
  double W = 0;
  int parent = -1;
  int parent_member = -1;  // index of this ISM's member in the parent
  int height = 0;
};

struct CompiledTree {
  std::vector<CompiledIsm> isms;
  int root = 0;
  std::vector<std::vector<int>> isms_at_height;
  std::vector<ObjectKey> leaves;  // distinct object members of all ISMs
};

// The compiled form of every ISM of `tree`. Throws std::invalid_argument for a malformed tree
// (no root, a member's votes outside the ISM's, unknown types or instances, a child that is not
// one level below its parent, expected_max_weight <= 0).
CompiledTree compileTree(const SceneModelSet& models, const IsmTree& tree);

}  // namespace asr::ism::detail
