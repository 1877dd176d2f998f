#include "sim/navigation/clearance_map.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace asr::sim {

ClearanceMap::ClearanceMap(const OccupancyGrid& grid)
    : width_(grid.width()), height_(grid.height()) {
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  distance_.assign(n, std::numeric_limits<double>::infinity());
  std::vector<int> nearest(n, -1);  // index of the nearest obstacle cell found so far
  // First in, first out: cells are read at `head` and appended at the end.
  std::vector<int> queue;
  queue.reserve(n);
  for (int iy = 0; iy < height_; ++iy)
    for (int ix = 0; ix < width_; ++ix)
      if (grid.state(ix, iy) != CellState::Free) {
        const int i = iy * width_ + ix;
        distance_[i] = 0;
        nearest[i] = i;
        queue.push_back(i);
      }
  // std::hypot of each cell offset (|dx|, |dy|) once, when first met: the wavefront asks for the
  // same few offsets again and again, and std::hypot was most of its time. Same values as calling
  // it each time (it ignores the signs; tests/sim/navigation/clearance_map_test.cpp).
  std::vector<double> offset_length(n, -1.0);  // by |dy| * width + |dx|
  const double res = grid.resolution();
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const int ix = i % width_, iy = i / width_;
    const int sx = nearest[i] % width_, sy = nearest[i] / width_;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = ix + dx, ny = iy + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
        const int j = ny * width_ + nx;
        const int ax = std::abs(nx - sx), ay = std::abs(ny - sy);
        double& length = offset_length[static_cast<std::size_t>(ay) * width_ + ax];
        if (length < 0) length = std::hypot(double(ax), double(ay));
        const double d = res * length;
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
