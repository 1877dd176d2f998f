#pragma once
// Viewing frustums in the one camera convention of asr-sim (docs/conventions.md):
// camera frame C has x along the view axis, y to the left, z up (same as the original NBV code's
// viewport frame). A point p_C is inside when ncp <= x <= fcp, |y| <= x*tan(fovx/2) and
// |z| <= x*tan(fovy/2).

#include <Eigen/Core>

#include "core/geometry/pose.h"

namespace asr {

struct FrustumParams {
  double fovx = 30.0 * M_PI / 180;  // full horizontal field of view, rad
  double fovy = 20.0 * M_PI / 180;  // full vertical field of view, rad
  double ncp = 0.4;                 // near clipping plane, m along the view axis
  double fcp = 1.5;                 // far clipping plane, m along the view axis
};

}  // namespace asr
