#include "sim/navigation/occupancy_rasterizer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asr::sim {
namespace {

void checkArguments(double resolution, const FloorBand& band) {
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw std::invalid_argument("rasterizeFloor: resolution must be > 0");
  if (!(band.z_min >= 0) || !(band.z_min < band.z_max))
    throw std::invalid_argument("rasterizeFloor: need 0 <= z_min < z_max");
}

// The room plus one ring of cells, all free.
OccupancyGrid emptyFloor(const Eigen::Vector2d& room_xy, double resolution) {
  const int width = static_cast<int>(std::ceil(room_xy.x() / resolution - 1e-9)) + 2;
  const int height = static_cast<int>(std::ceil(room_xy.y() / resolution - 1e-9)) + 2;
  return OccupancyGrid(Eigen::Vector2d::Constant(-resolution), resolution, width, height,
                       CellState::Free);
}

// The column box of cell (ix, iy) within the band.
Eigen::AlignedBox3d column(const OccupancyGrid& grid, int ix, int iy, const FloorBand& band) {
  const Eigen::Vector2d c = grid.cellCenter(ix, iy);
  const Eigen::Vector2d half = Eigen::Vector2d::Constant(grid.resolution() / 2);
  const Eigen::Vector2d lo = c - half, hi = c + half;
  return Eigen::AlignedBox3d(Eigen::Vector3d(lo.x(), lo.y(), band.z_min),
                             Eigen::Vector3d(hi.x(), hi.y(), band.z_max));
}

bool occupied(const CollisionWorld& world, const OccupancyGrid& grid, int ix, int iy,
              const Eigen::Vector2d& room_xy, const FloorBand& band) {
  const Eigen::Vector2d c = grid.cellCenter(ix, iy);
  const bool outside = c.x() < 0 || c.y() < 0 || c.x() > room_xy.x() || c.y() > room_xy.y();
  if (outside) return true;
  const Eigen::AlignedBox3d box = column(grid, ix, iy, band);
  return world.boxCollides(box.min(), box.max());
}

}  // namespace

OccupancyGrid rasterizeFloor(const CollisionWorld& world, const Eigen::Vector2d& room_xy,
                             double resolution, const FloorBand& band) {
  checkArguments(resolution, band);
  OccupancyGrid grid = emptyFloor(room_xy, resolution);
  for (int iy = 0; iy < grid.height(); ++iy)
    for (int ix = 0; ix < grid.width(); ++ix)
      if (occupied(world, grid, ix, iy, room_xy, band)) grid.setState(ix, iy, CellState::Occupied);
  return grid;
}

OccupancyGrid patchFloor(const OccupancyGrid& base, const CollisionWorld& world,
                         const Eigen::Vector2d& room_xy, double resolution, const FloorBand& band,
                         const std::vector<Eigen::AlignedBox3d>& changed) {
  checkArguments(resolution, band);
  const OccupancyGrid empty = emptyFloor(room_xy, resolution);
  if (base.width() != empty.width() || base.height() != empty.height() ||
      base.origin() != empty.origin() || base.resolution() != empty.resolution())
    throw std::invalid_argument("patchFloor: the base map is not of this room's grid");
  // Bullet compares bounds in single precision; a millimetre more than covers its rounding.
  constexpr double kRounding = 1e-3;
  OccupancyGrid grid = base;
  std::vector<char> done(static_cast<std::size_t>(grid.width()) * grid.height(), 0);
  for (Eigen::AlignedBox3d box : changed) {
    box.min().array() -= kRounding;
    box.max().array() += kRounding;
    if (box.isEmpty() || box.max().z() < band.z_min || box.min().z() > band.z_max) continue;
    // The cells the box's xy extent touches and one more on each side; then the exact test.
    const auto index = [&](double v, int axis, int cells) {
      const double i = std::floor((v - grid.origin()[axis]) / grid.resolution());
      return static_cast<int>(std::clamp(i, 0.0, double(cells - 1)));
    };
    const int x0 = std::max(0, index(box.min().x(), 0, grid.width()) - 1);
    const int y0 = std::max(0, index(box.min().y(), 1, grid.height()) - 1);
    const int x1 = std::min(grid.width() - 1, index(box.max().x(), 0, grid.width()) + 1);
    const int y1 = std::min(grid.height() - 1, index(box.max().y(), 1, grid.height()) + 1);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) {
        // What base's world occupies, `world` occupies too: only free cells can change.
        char& tested = done[static_cast<std::size_t>(iy) * grid.width() + ix];
        if (tested || grid.state(ix, iy) != CellState::Free) continue;
        if (!box.intersects(column(grid, ix, iy, band))) continue;
        tested = 1;
        if (occupied(world, grid, ix, iy, room_xy, band))
          grid.setState(ix, iy, CellState::Occupied);
      }
  }
  return grid;
}

}  // namespace asr::sim
