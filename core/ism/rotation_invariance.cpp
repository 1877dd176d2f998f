#include "core/ism/rotation_invariance.h"

#include <algorithm>

namespace asr::ism {

Pose3 normalizeRotationInvariant(const Pose3& X_WO, const Pose3& X_WR) {
  // The object's Y axis in the reference frame, and the shortest arc from the reference Y to it:
  // that arc, applied to the reference frame, is the canonical orientation.
  const Eigen::Matrix3d R_WR = X_WR.linear();
  const Eigen::Vector3d y_R = R_WR.transpose() * X_WO.linear().col(1);
  const Eigen::Quaterniond q_RO = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), y_R);
  return makePose(X_WO.translation(), Eigen::Quaterniond(R_WR) * q_RO);
}

namespace {
bool listed(const std::vector<int>& types, int type) {
  return std::find(types.begin(), types.end(), type) != types.end();
}
}  // namespace

void normalizeRotationInvariant(std::vector<Observation>& objects, const std::vector<int>& types) {
  for (Observation& o : objects)
    if (listed(types, o.type)) o.X_WO = normalizeRotationInvariant(o.X_WO);
}

void normalizeRotationInvariant(Demonstration& demo, const std::vector<int>& types) {
  for (Track& track : demo.tracks) {
    if (!listed(types, track.type)) continue;
    for (auto& X_WO : track.poses)
      if (X_WO) X_WO = normalizeRotationInvariant(*X_WO);
  }
}

}  // namespace asr::ism
