#pragma once
// Oriented boxes for furniture and object bounds: a box of full extents `size` centred on the
// origin of frame B and aligned with B's axes.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/pose.h"

namespace asr {

struct OrientedBox {
  Pose3 X_WB = Pose3::Identity();                  // box centre and axes in the world
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full extents along B's x, y, z, m (>= 0)

  // World-frame corners; corner i has +size/2 along B's axis k if bit k of i is set, else -size/2
  // (so corner 0 is (-,-,-) and corner 7 is (+,+,+)).
  std::array<Eigen::Vector3d, 8> corners() const;

  // True when p_W is inside the box or on its surface; points within 1e-9 m outside count as on
  // it, so that corners survive the rounding of the world-to-box transform.
  bool contains(const Eigen::Vector3d& p_W) const;

  // The smallest world-axis-aligned box that holds the oriented box.
  Eigen::AlignedBox3d worldBounds() const;
};

}  // namespace asr
