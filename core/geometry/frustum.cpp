#include "core/geometry/frustum.h"

#include <sstream>
#include <stdexcept>
#include <string>

namespace asr {
namespace {

[[noreturn]] void reject(const char* field, double value, const char* requirement) {
  std::ostringstream s;
  s << "FrustumParams." << field << " = " << value << " is invalid: it must be " << requirement;
  throw std::invalid_argument(s.str());
}

void checkFov(const char* field, double fov) {
  if (!(std::isfinite(fov) && fov > 0.0 && fov < M_PI)) reject(field, fov, "in (0, pi) rad");
}

}  // namespace

void validate(const FrustumParams& params) {
  checkFov("fovx", params.fovx);
  checkFov("fovy", params.fovy);
  if (!(std::isfinite(params.ncp) && params.ncp > 0.0)) {
    reject("ncp", params.ncp, "finite and > 0 m");
  }
  if (!std::isfinite(params.fcp)) reject("fcp", params.fcp, "finite");
  if (!(params.fcp > params.ncp)) {
    std::ostringstream s;
    s << "greater than ncp (" << params.ncp << " m)";
    reject("fcp", params.fcp, s.str().c_str());
  }
}

Frustum::Frustum(const Pose3& X_WC, const FrustumParams& params) : X_WC_(X_WC), params_(params) {
  validate(params);
  if (!isFinite(X_WC)) throw std::invalid_argument("Frustum: camera pose X_WC is not finite");
  const Pose3 X_CW = X_WC.inverse();
  R_CW_ = X_CW.linear();
  p_C_Wo_ = X_CW.translation();
  tan_half_fovx_ = std::tan(params.fovx / 2.0);
  tan_half_fovy_ = std::tan(params.fovy / 2.0);
}

std::array<Eigen::Vector3d, 8> Frustum::corners() const {
  std::array<Eigen::Vector3d, 8> out;
  const double depths[2] = {params_.ncp, params_.fcp};
  const double signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  for (int plane = 0; plane < 2; ++plane) {
    const double x = depths[plane];
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p_C(x, signs[k][0] * x * tan_half_fovx_,
                                signs[k][1] * x * tan_half_fovy_);
      out[4 * plane + k] = X_WC_ * p_C;
    }
  }
  return out;
}

std::array<Eigen::Vector4d, 6> Frustum::planes() const {
  const double tx = tan_half_fovx_;
  const double ty = tan_half_fovy_;
  // Camera-frame half-spaces; the four side planes pass through the camera centre (d = 0).
  const std::array<Eigen::Vector4d, 6> planes_C = {
      Eigen::Vector4d(1, 0, 0, -params_.ncp),  // x >= ncp
      Eigen::Vector4d(-1, 0, 0, params_.fcp),  // x <= fcp
      Eigen::Vector4d(tx, -1, 0, 0),           // y <= x tx
      Eigen::Vector4d(tx, 1, 0, 0),            // -y <= x tx
      Eigen::Vector4d(ty, 0, -1, 0),           // z <= x ty
      Eigen::Vector4d(ty, 0, 1, 0),            // -z <= x ty
  };
  std::array<Eigen::Vector4d, 6> out;
  for (std::size_t i = 0; i < planes_C.size(); ++i) {
    const Eigen::Vector4d plane = planes_C[i] / planes_C[i].head<3>().norm();
    // n_C . p_C + d = n_C . R_CW (p_W - t_WC) + d = n_W . p_W + (d - n_W . t_WC).
    const Eigen::Vector3d n_W = X_WC_.linear() * plane.head<3>();
    out[i] << n_W, plane(3) - n_W.dot(X_WC_.translation());
  }
  return out;
}

}  // namespace asr
