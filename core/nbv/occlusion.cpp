#include "core/nbv/occlusion.h"

#include <cmath>

#include "core/geometry/segment_box.h"

namespace asr::nbv {

bool hiddenBy(const std::vector<OrientedBox>& occluders, const Eigen::Vector3d& eye_W,
              const Eigen::Vector3d& x_W) {
  for (const OrientedBox& box : occluders)
    if (!box.contains(x_W) && segmentIntersectsBox(eye_W, x_W, box)) return true;
  return false;
}

PointOccluders::PointOccluders(const std::vector<OrientedBox>& occluders,
                               const Eigen::Vector3d& x_W, double reach)
    : x_W_(x_W) {
  for (const OrientedBox& box : occluders) {
    if (box.contains(x_W)) continue;
    const double radius = 0.5 * box.size.norm();
    const Eigen::Vector3d to_centre = box.X_WB.translation() - x_W;
    const double distance = to_centre.norm();
    if (distance - radius > reach) continue;  // beyond every eye
    Cone c;
    c.box = &box;
    c.near = distance - radius;
    if (distance > radius) {
      c.towards = to_centre / distance;
      c.cos_half = std::sqrt(1.0 - (radius / distance) * (radius / distance));
    }
    cones_.push_back(c);
  }
}

bool PointOccluders::hides(const Eigen::Vector3d& eye_W) const {
  const Eigen::Vector3d to_eye = eye_W - x_W_;
  const double length = to_eye.norm();
  for (const Cone& c : cones_) {
    if (c.near > length) continue;  // the box lies beyond the eye
    // Outside the cone of the box's bounding sphere (with a margin for rounding): clear.
    if (c.cos_half > -1 && to_eye.dot(c.towards) < (c.cos_half - 1e-9) * length) continue;
    if (segmentIntersectsBox(eye_W, x_W_, *c.box)) return true;
  }
  return false;
}

}  // namespace asr::nbv
