#include "core/geometry/quaternion.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace asr {
namespace {

std::string wxyzString(const Eigen::Quaterniond& q) {
  std::ostringstream s;
  s << "[" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]";
  return s.str();
}

}  // namespace

bool isFiniteQuaternion(const Eigen::Vector4d& wxyz) { return wxyz.allFinite(); }

bool isUnitQuaternion(const Eigen::Vector4d& wxyz, double tol) {
  return isFiniteQuaternion(wxyz) && std::abs(wxyz.norm() - 1.0) <= tol;
}

Eigen::Quaterniond normalizedOrThrow(const Eigen::Quaterniond& q) {
  const double n = q.norm();
  if (!std::isfinite(n) || n == 0.0) {
    throw std::invalid_argument("cannot normalise quaternion [w, x, y, z] = " + wxyzString(q) +
                                ": its norm is zero or not finite");
  }
  return Eigen::Quaterniond(q.coeffs() / n);
}

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  // |w| folds the double cover: d and -d give the same angle.
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

Eigen::Quaterniond averageQuaternions(const std::vector<Eigen::Quaterniond>& qs,
                                      const std::vector<double>* weights) {
  if (qs.empty()) throw std::invalid_argument("averageQuaternions: no quaternions given");
  if (weights != nullptr && weights->size() != qs.size()) {
    throw std::invalid_argument("averageQuaternions: " + std::to_string(weights->size()) +
                                " weights for " + std::to_string(qs.size()) + " quaternions");
  }
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  double weight_sum = 0.0;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const double w = weights ? (*weights)[i] : 1.0;
    if (!std::isfinite(w) || w < 0.0) {
      throw std::invalid_argument("averageQuaternions: weight " + std::to_string(i) + " is " +
                                  std::to_string(w) + ", must be finite and >= 0");
    }
    const Eigen::Vector4d q = normalizedOrThrow(qs[i]).coeffs();
    M += w * q * q.transpose();  // q q^T is the same for q and -q
    weight_sum += w;
  }
  if (weight_sum == 0.0) throw std::invalid_argument("averageQuaternions: all weights are 0");
  // Eigenvalues come in increasing order, so the last column belongs to the largest.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(M);
  Eigen::Vector4d v = solver.eigenvectors().col(3);
  if (v(3) < 0.0) v = -v;  // coeffs() order is x, y, z, w
  return Eigen::Quaterniond(v.normalized());
}

Eigen::Quaterniond quaternionFromRpy(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

double angleBetweenVectors(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (a.squaredNorm() == 0.0 || b.squaredNorm() == 0.0) {
    throw std::invalid_argument("angleBetweenVectors: the angle to a zero vector is undefined");
  }
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace asr
