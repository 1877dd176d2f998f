#include "core/geometry/oriented_box.h"

namespace asr {
namespace {

constexpr double kSurfaceTolerance = 1e-9;  // m

}  // namespace

std::array<Eigen::Vector3d, 8> OrientedBox::corners() const {
  const Eigen::Vector3d half = size / 2.0;
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p_B((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                              (i & 4) ? half.z() : -half.z());
    out[i] = X_WB * p_B;
  }
  return out;
}

bool OrientedBox::contains(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_B = X_WB.linear().transpose() * (p_W - X_WB.translation());
  return (p_B.cwiseAbs().array() <= (size / 2.0).array() + kSurfaceTolerance).all();
}

Eigen::AlignedBox3d OrientedBox::worldBounds() const {
  // Half extent along world axis j: sum_k |R_jk| * half_k (the box's support function).
  const Eigen::Vector3d half_W = X_WB.linear().cwiseAbs() * (size / 2.0);
  return Eigen::AlignedBox3d(X_WB.translation() - half_W, X_WB.translation() + half_W);
}

}  // namespace asr
