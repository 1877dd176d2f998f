#include "core/ism/ism_model.h"

#include <algorithm>

namespace asr::ism {
namespace {

// Below this distance (metres) the direction between object and reference is undefined.
constexpr double kMinRadius = 1e-12;

// The shortest-arc rotation taking +X to `v` (not normalised), as Eigen's setFromTwoVectors.
Eigen::Quaterniond directionQuat(const Eigen::Vector3d& v) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), v);
}

}  // namespace

Vote makeVote(const Pose3& X_WO, const Pose3& X_WF, int trackIndex) {
  const Eigen::Quaterniond q_o(X_WO.linear());
  const Eigen::Quaterniond q_f(X_WF.linear());
  const Eigen::Vector3d o_to_f = X_WF.translation() - X_WO.translation();

  Vote vote;
  vote.trackIndex = trackIndex;
  vote.radius = o_to_f.norm();
  if (vote.radius >= kMinRadius) {
    vote.objectToRefQuat = directionQuat(q_o.conjugate() * o_to_f);
    vote.refToObjectQuat = directionQuat(q_f.conjugate() * (-o_to_f));
  } else {
    vote.radius = 0.0;
  }
  vote.objectToRefPoseQuat = (q_o.conjugate() * q_f).normalized();
  vote.refToObjectPoseQuat = vote.objectToRefPoseQuat.conjugate();
  return vote;
}

Pose3 voteReference(const Pose3& X_WO, const Vote& vote) {
  const Eigen::Quaterniond q_o(X_WO.linear());
  const Eigen::Vector3d p_f =
      X_WO.translation() + (q_o * vote.objectToRefQuat) * Eigen::Vector3d::UnitX() * vote.radius;
  return makePose(p_f, q_o * vote.objectToRefPoseQuat);
}

Pose3 backProject(const Pose3& X_WF, const Vote& vote) {
  const Eigen::Quaterniond q_f(X_WF.linear());
  const Eigen::Vector3d p_o =
      X_WF.translation() + (q_f * vote.refToObjectQuat) * Eigen::Vector3d::UnitX() * vote.radius;
  return makePose(p_o, q_f * vote.refToObjectPoseQuat);
}

int internName(std::vector<std::string>& table, const std::string& name) {
  const int found = findName(table, name);
  if (found >= 0) return found;
  table.push_back(name);
  return static_cast<int>(table.size()) - 1;
}

int findName(const std::vector<std::string>& table, const std::string& name) {
  const auto it = std::find(table.begin(), table.end(), name);
  return it == table.end() ? -1 : static_cast<int>(it - table.begin());
}

}  // namespace asr::ism
