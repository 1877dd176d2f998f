#include "sim/navigation/clearance_map.h"

#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

namespace asr::sim {

ClearanceMap::ClearanceMap(const OccupancyGrid& grid)
    : width_(grid.width()), height_(grid.height()) {
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  distance_.assign(n, std::numeric_limits<double>::infinity());
  std::vector<int> nearest(n, -1);  // index of the nearest obstacle cell found so far
  std::deque<int> queue;
  for (int iy = 0; iy < height_; ++iy)
    for (int ix = 0; ix < width_; ++ix)
      if (grid.state(ix, iy) != CellState::Free) {
        const int i = iy * width_ + ix;
        distance_[i] = 0;
        nearest[i] = i;
        queue.push_back(i);
      }
  const double res = grid.resolution();
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const int ix = i % width_, iy = i / width_;
    const int sx = nearest[i] % width_, sy = nearest[i] / width_;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = ix + dx, ny = iy + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
        const int j = ny * width_ + nx;
        const double d = res * std::hypot(double(nx - sx), double(ny - sy));
        if (d < distance_[j]) {
          distance_[j] = d;
          nearest[j] = nearest[i];
          queue.push_back(j);
        }
      }
  }
}

double ClearanceMap::at(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_)
    throw std::out_of_range("ClearanceMap::at outside the grid");
  return distance_[static_cast<std::size_t>(iy) * width_ + ix];
}

}  // namespace asr::sim
