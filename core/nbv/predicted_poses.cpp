#include "core/nbv/predicted_poses.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/geometry/camera_convention.h"
#include "core/geometry/stereo_frustum.h"
#include "core/nbv/occlusion.h"

namespace asr::nbv {

int PredictedPose::activeCount() const {
  return static_cast<int>(std::count(active.begin(), active.end(), std::uint8_t{1}));
}

int PredictedPoses::addType(const PoseType& type) {
  if (type.name.empty()) throw std::invalid_argument("object type name must not be empty");
  if (typeIndex(type.name) >= 0)
    throw std::invalid_argument("object type '" + type.name + "' added twice");
  if (!std::isfinite(type.detection_runtime_s) || type.detection_runtime_s <= 0)
    throw std::invalid_argument("detection runtime of '" + type.name + "' must be > 0");
  PoseType t = type;
  for (auto& n : t.lines_O) {
    const double norm = n.norm();
    if (!std::isfinite(norm) || norm == 0)
      throw std::invalid_argument("a line of sight of '" + type.name + "' is zero or not finite");
    n /= norm;
  }
  types_.push_back(std::move(t));
  return static_cast<int>(types_.size()) - 1;
}

int PredictedPoses::typeIndex(const std::string& name) const {
  for (std::size_t i = 0; i < types_.size(); ++i)
    if (types_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::size_t PredictedPoses::addPose(int type, const std::string& instance_id, const Pose3& X_WB,
                                    int object) {
  if (type < 0 || type >= static_cast<int>(types_.size()))
    throw std::invalid_argument("unknown object type index " + std::to_string(type));
  if (!isFinite(X_WB)) throw std::invalid_argument("predicted pose must be finite");
  PredictedPose p;
  p.type = type;
  p.instance_id = instance_id;
  p.object = object;
  p.X_WB = X_WB;
  for (const auto& n : types_[type].lines_O) p.lines_W.push_back(X_WB.linear() * n);
  p.active.assign(p.lines_W.size(), 1);
  poses_.push_back(std::move(p));
  return poses_.size() - 1;
}

void PredictedPoses::setActive(std::size_t pose, std::size_t line, bool active) {
  if (pose >= poses_.size() || line >= poses_[pose].active.size())
    throw std::out_of_range("line " + std::to_string(line) + " of pose " + std::to_string(pose) +
                            " does not exist");
  poses_[pose].active[line] = active ? 1 : 0;
}

namespace {

UpdateReport countLines(const std::vector<PoseType>& types, const std::vector<PredictedPose>& poses,
                        const std::vector<int>* deactivated_per_pose) {
  std::map<std::pair<std::string, std::string>, ObjectLineCount> objects;
  UpdateReport report;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& p = poses[i];
    auto& o = objects[{types[p.type].name, p.instance_id}];
    o.type = types[p.type].name;
    o.instance_id = p.instance_id;
    const int active = p.activeCount();
    const int gone = deactivated_per_pose ? (*deactivated_per_pose)[i] : 0;
    o.active += active;
    o.total += static_cast<int>(p.active.size());
    o.deactivated += gone;
    report.active += active;
    report.deactivated += gone;
  }
  for (auto& [key, o] : objects) report.objects.push_back(o);
  return report;
}

}  // namespace

UpdateReport PredictedPoses::lineCounts() const { return countLines(types_, poses_, nullptr); }

UpdateReport PredictedPoses::updateSet(const Pose3& X_WP, const std::vector<int>& searched_types,
                                       const NbvParameters& params,
                                       const std::vector<OrientedBox>& occluders) {
  const StereoFrustum frustum(X_WP, params.mount.stereo_baseline, params.frustum);
  const Eigen::Vector3d camera = X_WP.translation();
  const Eigen::Vector3d minus_axis = -viewDirection(X_WP);
  const double cos_threshold = std::cos(params.update_angle_threshold);
  std::vector<int> gone(poses_.size(), 0);
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    auto& p = poses_[i];
    if (!searched_types.empty() &&
        std::find(searched_types.begin(), searched_types.end(), p.type) == searched_types.end())
      continue;
    const Eigen::Vector3d x_p = p.X_WB.translation();
    if (!frustum.contains(x_p, params.stereo_mode)) continue;
    if (hiddenBy(occluders, camera, x_p)) continue;
    const Eigen::Vector3d ref = params.line_reference == LineReference::Ray
                                    ? Eigen::Vector3d((camera - x_p).normalized())
                                    : minus_axis;
    for (std::size_t k = 0; k < p.lines_W.size(); ++k) {
      // f(angle, threshold) != 0  <=>  angle < threshold  <=>  cos(angle) > cos(threshold).
      if (p.active[k] && p.lines_W[k].dot(ref) > cos_threshold) {
        p.active[k] = 0;
        ++gone[i];
      }
    }
  }
  return countLines(types_, poses_, &gone);
}

}  // namespace asr::nbv
