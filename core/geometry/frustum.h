#pragma once
// Viewing frustums in the one camera convention of asr-sim (docs/conventions.md):
// camera frame C has x along the view axis, y to the left, z up (same as the original NBV code's
// viewport frame). A point p_C is inside when ncp <= x <= fcp, |y| <= x*tan(fovx/2) and
// |z| <= x*tan(fovy/2).

#include <array>
#include <cmath>

#include <Eigen/Core>

#include "core/geometry/pose.h"

namespace asr {

struct FrustumParams {
  double fovx = 30.0 * M_PI / 180;  // full horizontal field of view, rad
  double fovy = 20.0 * M_PI / 180;  // full vertical field of view, rad
  double ncp = 0.4;                 // near clipping plane, m along the view axis
  double fcp = 1.5;                 // far clipping plane, m along the view axis
};

// Throws std::invalid_argument naming the bad field unless fovx, fovy are in (0, pi) and
// 0 < ncp < fcp, all finite.
void validate(const FrustumParams& params);

// The truncated pyramid a camera at X_WC sees (paper Sec. IV; the original tests hypothesis
// positions as points against it). Points on the boundary are inside.
class Frustum {
 public:
  // Throws std::invalid_argument for invalid params or a non-finite pose.
  Frustum(const Pose3& X_WC, const FrustumParams& params);

  // Inline and branch-light: the NBV search calls this millions of times.
  bool contains(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d p_C = R_CW_ * p_W + p_C_Wo_;
    const double x = p_C.x();
    return x >= params_.ncp && x <= params_.fcp && std::abs(p_C.y()) <= x * tan_half_fovx_ &&
           std::abs(p_C.z()) <= x * tan_half_fovy_;
  }

  // World-frame corners, near plane first, then far plane; on each plane in the order
  // (+y, +z), (-y, +z), (-y, -z), (+y, -z) of C, i.e. top-left, top-right, bottom-right,
  // bottom-left as seen by the camera.
  std::array<Eigen::Vector3d, 8> corners() const;

  // Inward half-spaces (n, d) with unit n in world coordinates: p is inside iff n.p + d >= 0 for
  // all six. Order: near, far, left (+y), right (-y), top (+z), bottom (-z).
  std::array<Eigen::Vector4d, 6> planes() const;

  const Pose3& pose() const { return X_WC_; }
  const FrustumParams& params() const { return params_; }

 private:
  Pose3 X_WC_;
  FrustumParams params_;
  Eigen::Matrix3d R_CW_;    // rotation part of X_WC^-1
  Eigen::Vector3d p_C_Wo_;  // translation part of X_WC^-1: the world origin in C
  double tan_half_fovx_;
  double tan_half_fovy_;
};

}  // namespace asr
