#pragma once
// Distance from every cell centre of a floor map to the nearest occupied cell centre (metres),
// by a wavefront that carries each cell's nearest obstacle cell (exact up to rare
// sub-cell deviations). The planner reads it to keep the robot's body away from obstacles.

#include <vector>

#include "core/geometry/occupancy_grid.h"

namespace asr::sim {

class ClearanceMap {
 public:
  // Unknown cells count as occupied. A grid without any obstacle has infinite clearance.
  explicit ClearanceMap(const OccupancyGrid& grid);

  int width() const { return width_; }
  int height() const { return height_; }
  // Metres; throws std::out_of_range outside the grid.
  double at(int ix, int iy) const;

 private:
  int width_, height_;
  std::vector<double> distance_;
};

}  // namespace asr::sim
