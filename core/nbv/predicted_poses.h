#pragma once
// Predicted object poses with lines of sight, {(T_P, {n})} of the paper's Sec. VI-B: each pose
// carries its type's lines of sight rotated into the world, with an active flag per line, and
// updateSet(V) deactivates the lines a view has already looked along.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/oriented_box.h"
#include "core/geometry/pose.h"
#include "core/nbv/nbv_parameters.h"

namespace asr::nbv {

// Lines of sight of one type, at most (scenario and problem files are checked against it): every
// predicted pose carries its own copy of its type's lines, so a cloud of 10^5 poses stays under
// 2.5 GB.
constexpr std::size_t kMaxLinesOfSight = 1000;

struct PoseType {
  std::string name;
  std::vector<Eigen::Vector3d> lines_O;  // unit, object frame, pointing from the object outward
  double detection_runtime_s = 3.0;      // t(o) of Algo. 3
  int id = -1;  // the caller's id of the type (the ASR loop's TypeId), -1 for none; not used here
};

struct PredictedPose {
  int type = 0;  // index into PredictedPoses::types()
  std::string instance_id;
  // The point the NBV rates and its frame B: the centre of the object's bounding box, turned as
  // the object (so lines in the object frame are lines in B). Not the object's own pose, whose
  // origin is at the bottom of the box (core/asr/prediction_cloud.h).
  Pose3 X_WB = Pose3::Identity();
  std::vector<Eigen::Vector3d> lines_W;  // the type's lines rotated by X_WB
  std::vector<std::uint8_t> active;      // 1 = still searchable along lines_W[i]
  int object = -1;  // the caller's id of the object (the ASR loop's ObjectId), -1 for none

  int activeCount() const;
};

// Lines of one object (type, instance id) over all its predicted poses.
struct ObjectLineCount {
  std::string type;
  std::string instance_id;
  int deactivated = 0;  // by this updateSet call
  int active = 0;       // remaining after it
  int total = 0;
};

struct UpdateReport {
  int deactivated = 0;                   // over all poses
  int active = 0;                        // remaining over all poses
  std::vector<ObjectLineCount> objects;  // sorted by (type, instance id)
};

class PredictedPoses {
 public:
  // Adds a type; lines are normalised. Throws std::invalid_argument for a duplicate or empty
  // name, a zero or non-finite line, or a runtime that is not > 0. Returns its index.
  int addType(const PoseType& type);
  // Adds a pose of type `type` (an index from addType) with all lines active. A type without
  // lines is seen from everywhere (docs/scenario-format.md): un = 1 and updateSet never retires
  // it. Throws std::invalid_argument for an unknown type or a non-finite pose.
  // `object` is kept as the pose's caller id.
  std::size_t addPose(int type, const std::string& instance_id, const Pose3& X_WB, int object = -1);

  const std::vector<PoseType>& types() const { return types_; }
  // Index of a type by name, or -1.
  int typeIndex(const std::string& name) const;
  const std::vector<PredictedPose>& poses() const { return poses_; }
  std::size_t size() const { return poses_.size(); }
  // Sets the active flag of line `line` of pose `pose` (bounds-checked).
  void setActive(std::size_t pose, std::size_t line, bool active);

  // updateSet(V) (Sec. VI-B; docs/original-system.md, NBV normal removal): for every pose of a type
  // in `searched_types` (indices; empty = all types) inside the stereo frustum of pivot X_WP,
  // deactivate each active line within update_angle_threshold of the reference direction (the ray
  // from the pose to the pivot, or -x(V), per params.line_reference). A pose hidden behind one of
  // `occluders` from the pivot keeps its lines (core/nbv/occlusion.h).
  UpdateReport updateSet(const Pose3& X_WP, const std::vector<int>& searched_types,
                         const NbvParameters& params,
                         const std::vector<OrientedBox>& occluders = {});

  // Active and total lines per object without changing anything.
  UpdateReport lineCounts() const;

 private:
  std::vector<PoseType> types_;
  std::vector<PredictedPose> poses_;
};

}  // namespace asr::nbv
