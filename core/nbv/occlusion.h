#pragma once
// Objects already found hide the predicted poses behind them (a departure from the paper's
// Sec. VI-C, which rates and retires poses as if nothing stood in between; docs/nbv.md,
// "Occlusion by found objects"). A pose is hidden from a camera pivot when the segment from the
// pivot to the pose's box centre passes through the box of a found object that does not itself
// hold that centre (a prediction overlapping a found object is not hidden by it). A hidden pose
// adds no utility to a view, and updateSet(V) retires none of its lines, so a view blocked by a
// plate found there leaves the pose to be searched from elsewhere.

#include <vector>

#include <Eigen/Core>

#include "core/geometry/oriented_box.h"

namespace asr::nbv {

// True when `eye_W` cannot see `x_W` past one of `occluders` (see above).
bool hiddenBy(const std::vector<OrientedBox>& occluders, const Eigen::Vector3d& eye_W,
              const Eigen::Vector3d& x_W);

// The occluders of one point, prepared for many eyes: the indices of the boxes of `occluders`
// that could stand between the point and an eye at most `reach` away, each with the cone of
// directions (from the point) its bounding sphere covers, so that most eyes are cleared by one
// dot product. `occluders` must outlive it.
class PointOccluders {
 public:
  PointOccluders() = default;
  PointOccluders(const std::vector<OrientedBox>& occluders, const Eigen::Vector3d& x_W,
                 double reach);
  bool empty() const { return cones_.empty(); }
  // hiddenBy(occluders, eye_W, x_W) for |eye_W - x_W| <= reach, from the boxes kept.
  bool hides(const Eigen::Vector3d& eye_W) const;

 private:
  struct Cone {
    const OrientedBox* box = nullptr;
    Eigen::Vector3d towards = Eigen::Vector3d::Zero();  // unit, from the point to the centre
    double cos_half = -1;  // of the sphere's half angle seen from the point (-1: all around)
    double near = 0;       // distance from the point to the sphere's nearest surface
  };
  Eigen::Vector3d x_W_ = Eigen::Vector3d::Zero();
  std::vector<Cone> cones_;
};

}  // namespace asr::nbv
