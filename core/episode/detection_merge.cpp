#include "core/episode/detection_merge.h"

#include <stdexcept>

#include <Eigen/Geometry>

namespace asr {

bool mergeDetection(ObjectEstimate& e, const Detection& d) {
  if (d.object != e.estimate.object)
    throw std::invalid_argument("mergeDetection: a detection of another object");
  const Eigen::Quaterniond q_old(e.estimate.X_WO.linear()), q_new(d.X_WO.linear());
  const double distance = (d.X_WO.translation() - e.estimate.X_WO.translation()).norm();
  if (distance > kMergeDistance || q_old.angularDistance(q_new) > kMergeAngle) return false;
  const double w = 1.0 / (e.detections + 1);
  const Eigen::Vector3d p = (1 - w) * e.estimate.X_WO.translation() + w * d.X_WO.translation();
  Pose3 merged = Pose3::Identity();
  merged.linear() = q_old.slerp(w, q_new).toRotationMatrix();
  merged.translation() = p;
  e.estimate.X_WO = merged;
  ++e.detections;
  return true;
}

}  // namespace asr
