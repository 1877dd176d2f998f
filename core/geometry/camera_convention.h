#pragma once
// The one camera convention of asr-sim (docs/conventions.md), the viewport frame of the original
// NBV code (paper Sec. IV):
//
//            z (up)
//            |
//            |  / view axis
//            | /
//   y (left) C---------> x
//
// Camera frame C: x along the view axis, y to the left, z up. A camera pose is X_WC.
//
// Renderers, images and OpenCV use the optical frame O instead: z forward, x right, y down.
// Convert only at that edge, with toOpticalFrame / fromOpticalFrame.
//
// Pan/tilt (the robot's PTU): pan turns about +z, positive pan looks LEFT; tilt turns about the
// panned +y, positive tilt looks UP. Because a positive rotation about +y turns +x downward,
// tilt up is Ry(-tilt): R = Rz(pan) * Ry(-tilt), and the view direction is
// (cos(tilt) cos(pan), cos(tilt) sin(pan), sin(tilt)).

#include <Eigen/Core>

#include "core/geometry/pose.h"

namespace asr {

// The view axis of camera pose X_WC in world coordinates (its x column).
Eigen::Vector3d viewDirection(const Pose3& X_WC);

// The camera pose X_WC at `eye_W` looking at `target_W`, rolled so that C's z is as close to
// `up_W` as possible. If the view is (nearly) parallel to `up_W`, the world axis X, Y or Z least
// aligned with the view is used as up instead (X first on ties, so looking straight down puts
// the image top towards world +X). Throws std::invalid_argument if eye == target, `up_W` is
// zero or any input is not finite.
Pose3 lookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
             const Eigen::Vector3d& up_W = Eigen::Vector3d::UnitZ());

// R_CO: the rotation of the optical frame O in camera frame C; its columns are O's x (right =
// -y_C), y (down = -z_C) and z (forward = x_C).
Eigen::Matrix3d R_CO_optical();

// X_WO = X_WC * R_CO: the same camera, described in the optical convention.
Pose3 toOpticalFrame(const Pose3& X_WC);

// X_WC = X_WO * R_CO^-1: the inverse of toOpticalFrame.
Pose3 fromOpticalFrame(const Pose3& X_WO);

// The PTU rotation for (pan, tilt) in radians, as a pose with zero translation (see above).
Pose3 panTiltRotation(double pan, double tilt);

// The latitude of a view direction in [-pi/2, pi/2]: asin(z/|v|), computed as
// atan2(z, |(x, y)|). Equals the tilt of panTiltRotation. Zero vector gives 0.
double tiltOf(const Eigen::Vector3d& view_dir);

// The azimuth of a view direction about +z in (-pi, pi]: atan2(y, x). Equals the pan of
// panTiltRotation when |tilt| < pi/2. Zero vector gives 0.
double azimuthOf(const Eigen::Vector3d& view_dir);

}  // namespace asr
