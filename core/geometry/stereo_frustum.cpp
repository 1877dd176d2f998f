#include "core/geometry/stereo_frustum.h"

#include <cmath>
#include <stdexcept>

namespace asr {

StereoMode parseStereoMode(const std::string& name) {
  if (name == "both") return StereoMode::Both;
  if (name == "either") return StereoMode::Either;
  if (name == "left") return StereoMode::Left;
  if (name == "right") return StereoMode::Right;
  throw std::invalid_argument("unknown stereo mode \"" + name +
                              "\": expected both, either, left or right");
}

const char* toString(StereoMode mode) {
  switch (mode) {
    case StereoMode::Both:
      return "both";
    case StereoMode::Either:
      return "either";
    case StereoMode::Left:
      return "left";
    case StereoMode::Right:
      return "right";
  }
  throw std::invalid_argument("toString: invalid StereoMode value " +
                              std::to_string(static_cast<int>(mode)));
}

std::pair<Pose3, Pose3> stereoCameraPoses(const Pose3& X_WP, double baseline) {
  if (!(std::isfinite(baseline) && baseline >= 0.0)) {
    throw std::invalid_argument("stereo baseline = " + std::to_string(baseline) +
                                " m is invalid: it must be finite and >= 0");
  }
  Pose3 X_PL = Pose3::Identity();
  X_PL.translation() = Eigen::Vector3d(0.0, baseline / 2.0, 0.0);
  Pose3 X_PR = Pose3::Identity();
  X_PR.translation() = Eigen::Vector3d(0.0, -baseline / 2.0, 0.0);
  return {X_WP * X_PL, X_WP * X_PR};
}

StereoFrustum::StereoFrustum(const Pose3& X_WP, double baseline, const FrustumParams& params)
    : StereoFrustum(stereoCameraPoses(X_WP, baseline), params) {}

StereoFrustum::StereoFrustum(const std::pair<Pose3, Pose3>& cameras, const FrustumParams& params)
    : left_(cameras.first, params), right_(cameras.second, params) {}

}  // namespace asr
