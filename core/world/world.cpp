#include "core/world/world.h"

namespace asr {

Eigen::AlignedBox3d ObjectType::boxO() const {
  if (box) return *box;
  const Eigen::Vector3d half(size.x() / 2, size.y() / 2, 0.0);
  return Eigen::AlignedBox3d(-half, half + Eigen::Vector3d(0, 0, size.z()));
}

}  // namespace asr
