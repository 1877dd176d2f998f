#include "core/geometry/segment_box.h"

#include <algorithm>
#include <cmath>

namespace asr {

bool segmentIntersectsBox(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                          const OrientedBox& box) {
  const Pose3 X_BW = box.X_WB.inverse();
  const Eigen::Vector3d a = X_BW * a_W;
  const Eigen::Vector3d d = X_BW * b_W - a;
  const Eigen::Vector3d half = box.size / 2;
  double t0 = 0.0, t1 = 1.0;  // the part of the segment inside every slab so far
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (std::abs(a[k]) > half[k]) return false;  // parallel to the slab and outside it
      continue;
    }
    double lo = (-half[k] - a[k]) / d[k];
    double hi = (half[k] - a[k]) / d[k];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace asr
