#include "sim/navigation/occupancy_rasterizer.h"

#include <cmath>
#include <stdexcept>

namespace asr::sim {

OccupancyGrid rasterizeFloor(const CollisionWorld& world, const Eigen::Vector2d& room_xy,
                             double resolution, const FloorBand& band) {
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw std::invalid_argument("rasterizeFloor: resolution must be > 0");
  if (!(band.z_min >= 0) || !(band.z_min < band.z_max))
    throw std::invalid_argument("rasterizeFloor: need 0 <= z_min < z_max");
  const int width = static_cast<int>(std::ceil(room_xy.x() / resolution - 1e-9)) + 2;
  const int height = static_cast<int>(std::ceil(room_xy.y() / resolution - 1e-9)) + 2;
  OccupancyGrid grid(Eigen::Vector2d::Constant(-resolution), resolution, width, height,
                     CellState::Free);
  const Eigen::Vector2d half = Eigen::Vector2d::Constant(resolution / 2);
  for (int iy = 0; iy < height; ++iy) {
    for (int ix = 0; ix < width; ++ix) {
      const Eigen::Vector2d c = grid.cellCenter(ix, iy);
      const bool outside = c.x() < 0 || c.y() < 0 || c.x() > room_xy.x() || c.y() > room_xy.y();
      const Eigen::Vector2d lo = c - half, hi = c + half;
      if (outside || world.boxCollides(Eigen::Vector3d(lo.x(), lo.y(), band.z_min),
                                       Eigen::Vector3d(hi.x(), hi.y(), band.z_max)))
        grid.setState(ix, iy, CellState::Occupied);
    }
  }
  return grid;
}

}  // namespace asr::sim
