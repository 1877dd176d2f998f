#include "sim/render/render_camera.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace asr::sim {
namespace {

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("RenderCamera: ") + name +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

}  // namespace

Eigen::Matrix3d RenderCamera::rotationEyeFromCamera() {
  Eigen::Matrix3d R_EC;
  R_EC << 0, -1, 0,  //
      0, 0, 1,       //
      -1, 0, 0;
  return R_EC;
}

RenderCamera RenderCamera::perspective(const Pose3& X_WC, double fovy_rad, double aspect,
                                       double near, double far) {
  requirePositive(fovy_rad, "fovy");
  requirePositive(aspect, "aspect");
  requirePositive(near, "near");
  requirePositive(far, "far");
  if (fovy_rad >= std::numbers::pi) {
    throw std::invalid_argument("RenderCamera: fovy must be below pi, got " +
                                std::to_string(fovy_rad));
  }
  if (far <= near) {
    throw std::invalid_argument("RenderCamera: far (" + std::to_string(far) +
                                ") must exceed near (" + std::to_string(near) + ")");
  }
  Pose3 X_EC = Pose3::Identity();
  X_EC.linear() = rotationEyeFromCamera();
  const Pose3 X_EW = X_EC * X_WC.inverse();

  // gluPerspective.
  const double f = 1.0 / std::tan(fovy_rad / 2.0);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = f / aspect;
  P(1, 1) = f;
  P(2, 2) = (far + near) / (near - far);
  P(2, 3) = 2.0 * far * near / (near - far);
  P(3, 2) = -1.0;
  return RenderCamera(X_EW.matrix().cast<float>(), P.cast<float>(), false);
}

RenderCamera RenderCamera::lookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                                  double fovy_rad, double aspect, double near, double far) {
  Pose3 X_WC = Pose3::Identity();
  X_WC.linear() = lookAtRotation(eye_W, target_W);
  X_WC.translation() = eye_W;
  return perspective(X_WC, fovy_rad, aspect, near, far);
}

Eigen::Matrix3d RenderCamera::lookAtRotation(const Eigen::Vector3d& eye_W,
                                             const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d forward = target_W - eye_W;
  if (!(forward.norm() > 1e-12)) {
    throw std::invalid_argument("RenderCamera::lookAt: eye and target coincide");
  }
  const Eigen::Vector3d x = forward.normalized();
  // Camera z (image up) is world z made orthogonal to the view axis; world y if they are parallel.
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(x.dot(up)) > 1.0 - 1e-9) {
    up = Eigen::Vector3d::UnitY();
  }
  const Eigen::Vector3d y = up.cross(x).normalized();
  Eigen::Matrix3d R_WC;
  R_WC << x, y, x.cross(y);
  return R_WC;
}

std::optional<Eigen::Vector2d> RenderCamera::pixelOf(const Eigen::Vector3d& p_W, int width,
                                                     int height) const {
  const Eigen::Vector4d clip =
      projection_.cast<double>() * view_.cast<double>() * p_W.homogeneous();
  if (!(clip.w() > 0.0)) return std::nullopt;
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  // GL's viewport transform, with the rows flipped as endFrame flips them.
  return Eigen::Vector2d((ndc.x() + 1.0) / 2.0 * width, (1.0 - ndc.y()) / 2.0 * height);
}

RenderCamera RenderCamera::topDown(const Eigen::Vector2d& centre_W, double width_m, double aspect,
                                   double z_min, double z_max) {
  requirePositive(width_m, "width");
  requirePositive(aspect, "aspect");
  if (!(z_max > z_min)) {
    throw std::invalid_argument("RenderCamera::topDown: z_max (" + std::to_string(z_max) +
                                ") must exceed z_min (" + std::to_string(z_min) + ")");
  }
  // Eye above the centre at z_max looking down: E axes are world axes, only translated.
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<3, 1>(0, 3) = Eigen::Vector3d(-centre_W.x(), -centre_W.y(), -z_max);

  // glOrtho with near = 0 and far = z_max - z_min.
  const double half_w = width_m / 2.0;
  const double half_h = half_w / aspect;
  const double depth = z_max - z_min;
  Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
  P(0, 0) = 1.0 / half_w;
  P(1, 1) = 1.0 / half_h;
  P(2, 2) = -2.0 / depth;
  P(2, 3) = -1.0;
  return RenderCamera(view.cast<float>(), P.cast<float>(), true);
}

}  // namespace asr::sim
