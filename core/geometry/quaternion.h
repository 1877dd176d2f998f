#pragma once
// Quaternion checks and statistics. Files store quaternions as [w, x, y, z]
// (docs/conventions.md); note that Eigen's coeffs() order is [x, y, z, w].

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace asr {

// True when all four components are finite numbers.
bool isFiniteQuaternion(const Eigen::Vector4d& wxyz);

// True when `wxyz` is finite and its norm is within `tol` of 1.
bool isUnitQuaternion(const Eigen::Vector4d& wxyz, double tol = 1e-3);

// `q` scaled to unit norm. Throws std::invalid_argument for a zero, NaN or infinite norm.
Eigen::Quaterniond normalizedOrThrow(const Eigen::Quaterniond& q);

// The rotation angle of a^-1 * b in [0, pi]. q and -q are the same rotation (angle 0). Uses
// 2*atan2(|v|, |w|), which stays accurate for nearly equal inputs where acos(w) loses digits.
// Inputs need not be exactly unit (the formula is scale invariant).
double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// The weighted mean rotation by Markley et al. (2007): the eigenvector of the largest eigenvalue
// of sum_i w_i q_i q_i^T. Insensitive to the signs of the inputs; the result has w >= 0.
// `weights` (default all 1) must match `qs` in size, be finite, >= 0 and not all 0.
// Throws std::invalid_argument on empty input, bad weights or a quaternion of zero/NaN norm.
Eigen::Quaterniond averageQuaternions(const std::vector<Eigen::Quaterniond>& qs,
                                      const std::vector<double>* weights = nullptr);

// Rz(yaw) * Ry(pitch) * Rx(roll): roll about x first, then pitch about y, then yaw about z,
// all about fixed (world) axes.
Eigen::Quaterniond quaternionFromRpy(double roll, double pitch, double yaw);

// The angle between two vectors in [0, pi] as atan2(|a x b|, a.b), accurate near 0 and pi.
// Throws std::invalid_argument if either vector is zero.
double angleBetweenVectors(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace asr
