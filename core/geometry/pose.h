#pragma once
// Rigid transforms named by frames (monogram notation): X_AB is the pose of frame B expressed in
// frame A, so p_A = X_AB * p_B and X_AC = X_AB * X_BC. W = world, R = robot base, C = camera,
// O = object, F = scene reference. All lengths are metres, all angles radians.

#include <Eigen/Geometry>

namespace asr {

using Pose3 = Eigen::Isometry3d;

// A pose from a position and a (normalised) orientation.
Pose3 makePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation);

// A pose on the floor plane: position (x, y, z) and a rotation `yaw` about +z.
Pose3 makePlanarPose(double x, double y, double yaw, double z = 0.0);

// The pose of B relative to A, given both in a common frame: X_AB = X_WA^-1 * X_WB.
Pose3 relativePose(const Pose3& X_WA, const Pose3& X_WB);

// Orientation of a pose as a unit quaternion (w >= 0, so equal rotations compare equal).
Eigen::Quaterniond orientationOf(const Pose3& X);

// True when every entry of the pose's matrix is finite.
bool isFinite(const Pose3& X);

// The pose a fraction t in [0, 1] of the way from a to b: position interpolated linearly,
// orientation by slerp along the shorter arc. Throws std::invalid_argument for t outside [0, 1].
Pose3 interpolate(const Pose3& a, const Pose3& b, double t);

}  // namespace asr
