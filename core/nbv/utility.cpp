#include "core/nbv/utility.h"

#include <algorithm>
#include <cmath>

#include "core/nbv/raised_cosine.h"

namespace asr::nbv {

double sideUtility(const Eigen::Vector3d& camera, const Eigen::Vector3d& axis,
                   const Eigen::Vector3d& x_p, const FrustumParams& frustum) {
  const Eigen::Vector3d ray = x_p - camera;
  const double norm = ray.norm();
  if (norm == 0) return 0.0;
  return raisedCosine(clampedAcos(axis.dot(ray) / norm),
                      0.5 * std::min(frustum.fovx, frustum.fovy));
}

double proximityUtility(const Eigen::Vector3d& camera, const Eigen::Vector3d& axis,
                        const Eigen::Vector3d& x_p, const FrustumParams& frustum) {
  const double depth = axis.dot(x_p - camera);
  return raisedCosine(std::abs(depth - 0.5 * (frustum.fcp + frustum.ncp)),
                      0.5 * std::abs(frustum.fcp - frustum.ncp));
}

double orientationUtility(const Eigen::Vector3d& camera, const Eigen::Vector3d& axis,
                          const Eigen::Vector3d& x_p, const std::vector<Eigen::Vector3d>& lines_W,
                          const std::vector<std::uint8_t>& active, const NbvParameters& params) {
  if (lines_W.empty()) return 1.0;
  Eigen::Vector3d ref = -axis;
  if (params.line_reference == LineReference::Ray) {
    ref = camera - x_p;
    const double norm = ref.norm();
    if (norm == 0) return 0.0;
    ref /= norm;
  }
  // f decreases in the angle, so the best line is the one with the largest cosine.
  double best = -2.0;
  for (std::size_t k = 0; k < lines_W.size(); ++k)
    if (active[k]) best = std::max(best, lines_W[k].dot(ref));
  if (best < -1.5) return 0.0;
  return raisedCosine(clampedAcos(best), params.normal_angle_threshold);
}

double poseUtility(const Eigen::Vector3d& camera, const Eigen::Vector3d& axis,
                   const Eigen::Vector3d& x_p, const std::vector<Eigen::Vector3d>& lines_W,
                   const std::vector<std::uint8_t>& active, const NbvParameters& params) {
  const double ua = params.use_side_utility ? sideUtility(camera, axis, x_p, params.frustum) : 1.0;
  const double ud =
      params.use_proximity_utility ? proximityUtility(camera, axis, x_p, params.frustum) : 1.0;
  double un = 1.0;
  if (params.use_orientation_utility)
    un = orientationUtility(camera, axis, x_p, lines_W, active, params);
  else if (!lines_W.empty() && std::find(active.begin(), active.end(), 1) == active.end())
    un = 0.0;  // fully retired poses are never searched, whatever the switch
  return ua * ud * un;
}

}  // namespace asr::nbv
