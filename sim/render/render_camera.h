#pragma once
// The view and projection a frame is rendered with, built from the project's camera convention
// (camera frame C: x along the view axis, y left, z up) or as a top-down map view.

#include <optional>

#include <Eigen/Core>

#include "core/geometry/pose.h"

namespace asr::sim {

class RenderCamera {
 public:
  // A pinhole camera at X_WC looking along its +x axis, +z up in the image. `fovy_rad` is the
  // full vertical field of view, `aspect` = image width / height, 0 < near < far in metres.
  // Throws std::invalid_argument for out-of-range values.
  static RenderCamera perspective(const Pose3& X_WC, double fovy_rad, double aspect, double near,
                                  double far);

  // A perspective camera at `eye_W` looking at `target_W` with world +z up in the image (world
  // +y when looking straight down or up).
  static RenderCamera lookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                             double fovy_rad, double aspect, double near, double far);

  // The rotation of lookAt's camera frame C in the world (x to the target, z up in the image).
  static Eigen::Matrix3d lookAtRotation(const Eigen::Vector3d& eye_W,
                                        const Eigen::Vector3d& target_W);

  // An orthographic map view looking down world -z: world +x to the right, +y up in the image,
  // `width_m` metres across, centred on `centre_W`. Geometry with z in [z_min, z_max] is drawn.
  static RenderCamera topDown(const Eigen::Vector2d& centre_W, double width_m, double aspect,
                              double z_min = -1.0, double z_max = 10.0);

  // GL eye frame E (x right, y up, looking along -z) from world: p_E = view * p_W.
  const Eigen::Matrix4f& viewMatrix() const { return view_; }
  // Eye to clip coordinates.
  const Eigen::Matrix4f& projectionMatrix() const { return projection_; }
  bool isOrthographic() const { return orthographic_; }

  // Where p_W lands in a width x height frame drawn with this camera, in pixels of Image: x to
  // the right, y down, (0, 0) the top-left corner of the top-left pixel (its centre is at
  // (0.5, 0.5)). Points off the frame give coordinates outside [0, width] x [0, height]; a point
  // behind a perspective camera, or in its eye plane, projects nowhere (empty).
  std::optional<Eigen::Vector2d> pixelOf(const Eigen::Vector3d& p_W, int width, int height) const;

  // GL eye frame E expressed in camera frame C (x_E = -y_C, y_E = z_C, z_E = -x_C).
  static Eigen::Matrix3d rotationEyeFromCamera();

 private:
  RenderCamera(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection, bool orthographic)
      : view_(view), projection_(projection), orthographic_(orthographic) {}

  Eigen::Matrix4f view_;
  Eigen::Matrix4f projection_;
  bool orthographic_;
};

}  // namespace asr::sim
