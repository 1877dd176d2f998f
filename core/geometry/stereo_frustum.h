#pragma once
// The stereo camera of the original NBV (paper Sec. IV; StereoCameraModelFilter): two equal
// frustums side by side. The pivot P is the midpoint between the cameras, in the camera
// convention (x view axis, y left, z up); the left camera sits at +baseline/2 along P's y, the
// right one at -baseline/2, both with P's orientation.

#include <string>
#include <utility>

#include <Eigen/Core>

#include "core/geometry/frustum.h"
#include "core/geometry/pose.h"

namespace asr {

// Which cameras must see a point. Both (the default, the original's INTERSECTION mode) needs
// both; Either (the original's BOTH, a union) needs at least one; Left/Right need that camera.
enum class StereoMode { Both, Either, Left, Right };

// "both", "either", "left" or "right"; throws std::invalid_argument for anything else.
StereoMode parseStereoMode(const std::string& name);

// The lower-case name that parseStereoMode accepts.
const char* toString(StereoMode mode);

// {X_WL, X_WR}: the left and right camera poses for pivot X_WP. Throws std::invalid_argument
// unless the baseline is finite and >= 0.
std::pair<Pose3, Pose3> stereoCameraPoses(const Pose3& X_WP, double baseline);

class StereoFrustum {
 public:
  // Throws std::invalid_argument for a bad baseline, bad params or a non-finite pivot pose.
  StereoFrustum(const Pose3& X_WP, double baseline, const FrustumParams& params);

  bool contains(const Eigen::Vector3d& p_W, StereoMode mode = StereoMode::Both) const {
    switch (mode) {
      case StereoMode::Both:
        return left_.contains(p_W) && right_.contains(p_W);
      case StereoMode::Either:
        return left_.contains(p_W) || right_.contains(p_W);
      case StereoMode::Left:
        return left_.contains(p_W);
      case StereoMode::Right:
        return right_.contains(p_W);
    }
    return false;  // unreachable for valid enumerators
  }

  const Frustum& left() const { return left_; }
  const Frustum& right() const { return right_; }

 private:
  StereoFrustum(const std::pair<Pose3, Pose3>& cameras, const FrustumParams& params);

  Frustum left_;
  Frustum right_;
};

}  // namespace asr
