#include "core/geometry/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

namespace asr {

OccupancyGrid::OccupancyGrid(const Eigen::Vector2d& origin, double resolution, int width,
                             int height, CellState fill)
    : origin_(origin), resolution_(resolution), width_(width), height_(height) {
  if (!origin.allFinite()) throw std::invalid_argument("occupancy grid origin must be finite");
  if (!std::isfinite(resolution) || resolution <= 0)
    throw std::invalid_argument("occupancy grid resolution must be > 0");
  if (width < 0 || height < 0)
    throw std::invalid_argument("occupancy grid width and height must be >= 0");
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

CellState OccupancyGrid::state(int ix, int iy) const {
  if (!inBounds(ix, iy))
    throw std::out_of_range("occupancy cell (" + std::to_string(ix) + ", " + std::to_string(iy) +
                            ") outside the " + std::to_string(width_) + " x " +
                            std::to_string(height_) + " grid");
  return cells_[static_cast<std::size_t>(iy) * width_ + ix];
}

void OccupancyGrid::setState(int ix, int iy, CellState s) {
  if (!inBounds(ix, iy))
    throw std::out_of_range("occupancy cell (" + std::to_string(ix) + ", " + std::to_string(iy) +
                            ") outside the " + std::to_string(width_) + " x " +
                            std::to_string(height_) + " grid");
  cells_[static_cast<std::size_t>(iy) * width_ + ix] = s;
}

std::optional<Eigen::Vector2i> OccupancyGrid::cellOf(const Eigen::Vector2d& p_W) const {
  const Eigen::Vector2d q = (p_W - origin_) / resolution_;
  if (!q.allFinite()) return std::nullopt;
  const double fx = std::floor(q.x()), fy = std::floor(q.y());
  if (fx < 0 || fy < 0 || fx >= width_ || fy >= height_) return std::nullopt;
  return Eigen::Vector2i(static_cast<int>(fx), static_cast<int>(fy));
}

Eigen::Vector2d OccupancyGrid::cellCenter(int ix, int iy) const {
  return origin_ + (Eigen::Vector2d(ix, iy) + Eigen::Vector2d::Constant(0.5)) * resolution_;
}

CellState OccupancyGrid::stateAt(const Eigen::Vector2d& p_W) const {
  const auto c = cellOf(p_W);
  return c ? cells_[static_cast<std::size_t>(c->y()) * width_ + c->x()] : CellState::Unknown;
}

OccupancyGrid OccupancyGrid::inflated(double radius) const {
  if (!std::isfinite(radius) || radius < 0)
    throw std::invalid_argument("inflation radius must be finite and >= 0");
  OccupancyGrid out = *this;
  const int reach = static_cast<int>(std::floor(radius / resolution_));
  // The disk's cells in row dy are dx in [-w(dy), w(dy)] (the distance grows with |dx|), so each
  // occupied cell stamps one span per row; w < 0: the row holds none.
  std::vector<int> half_width(2 * reach + 1, -1);
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = 0; dx <= reach; ++dx)
      if (std::hypot(dx, dy) * resolution_ <= radius) half_width[dy + reach] = dx;
  for (int iy = 0; iy < height_; ++iy)
    for (int ix = 0; ix < width_; ++ix) {
      if (cells_[static_cast<std::size_t>(iy) * width_ + ix] != CellState::Occupied) continue;
      for (int dy = -reach; dy <= reach; ++dy) {
        const int w = half_width[dy + reach], y = iy + dy;
        if (w < 0 || y < 0 || y >= height_) continue;
        const auto row = out.cells_.begin() + static_cast<std::ptrdiff_t>(y) * width_;
        std::fill(row + std::max(0, ix - w), row + std::min(width_ - 1, ix + w) + 1,
                  CellState::Occupied);
      }
    }
  return out;
}

void OccupancyGrid::fillBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, CellState s) {
  for (int iy = 0; iy < height_; ++iy)
    for (int ix = 0; ix < width_; ++ix) {
      const Eigen::Vector2d c = cellCenter(ix, iy);
      if ((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all())
        cells_[static_cast<std::size_t>(iy) * width_ + ix] = s;
    }
}

std::vector<bool> reachableCells(const OccupancyGrid& grid, const Eigen::Vector2d& start_W) {
  const int w = grid.width(), h = grid.height();
  std::vector<bool> reached(static_cast<std::size_t>(w) * h, false);
  std::optional<Eigen::Vector2i> seed;
  double best = std::numeric_limits<double>::infinity();
  for (int iy = 0; iy < h; ++iy)
    for (int ix = 0; ix < w; ++ix) {
      if (grid.state(ix, iy) != CellState::Free) continue;
      const double d = (grid.cellCenter(ix, iy) - start_W).squaredNorm();
      if (d < best) best = d, seed = Eigen::Vector2i(ix, iy);
    }
  if (!seed) return reached;
  std::deque<Eigen::Vector2i> open{*seed};
  reached[static_cast<std::size_t>(seed->y()) * w + seed->x()] = true;
  while (!open.empty()) {
    const Eigen::Vector2i c = open.front();
    open.pop_front();
    for (const Eigen::Vector2i& d : {Eigen::Vector2i(1, 0), Eigen::Vector2i(-1, 0),
                                     Eigen::Vector2i(0, 1), Eigen::Vector2i(0, -1)}) {
      const Eigen::Vector2i n = c + d;
      if (!grid.inBounds(n.x(), n.y()) || grid.state(n.x(), n.y()) != CellState::Free) continue;
      const std::size_t i = static_cast<std::size_t>(n.y()) * w + n.x();
      if (reached[i]) continue;
      reached[i] = true;
      open.push_back(n);
    }
  }
  return reached;
}

}  // namespace asr
