#pragma once
// A 2D occupancy grid of the floor (paper Sec. VI-C: positions "too close to an obstacle on the
// 2D environment map" are discarded). Cell (ix, iy) covers [origin + (ix, iy) * resolution,
// origin + (ix + 1, iy + 1) * resolution) in world xy; ix grows along +x, iy along +y.
// The simulator fills it from the world; the NBV search reads its inflated copy.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace asr {

enum class CellState : std::uint8_t { Free, Occupied, Unknown };

class OccupancyGrid {
 public:
  // An empty grid (0 x 0 cells): every point is Unknown.
  OccupancyGrid() = default;
  // Throws std::invalid_argument unless resolution > 0, width, height >= 0 and all finite.
  OccupancyGrid(const Eigen::Vector2d& origin, double resolution, int width, int height,
                CellState fill = CellState::Unknown);

  const Eigen::Vector2d& origin() const { return origin_; }
  double resolution() const { return resolution_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Metric extent (width, height) * resolution.
  Eigen::Vector2d size() const { return Eigen::Vector2d(width_, height_) * resolution_; }

  bool inBounds(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  // Throws std::out_of_range outside the grid.
  CellState state(int ix, int iy) const;
  void setState(int ix, int iy, CellState s);

  // The cell containing p_W, or nothing outside the grid.
  std::optional<Eigen::Vector2i> cellOf(const Eigen::Vector2d& p_W) const;
  Eigen::Vector2d cellCenter(int ix, int iy) const;
  // The state at p_W; Unknown outside the grid.
  CellState stateAt(const Eigen::Vector2d& p_W) const;

  // A copy in which every cell whose centre lies within `radius` (m) of an occupied cell's
  // centre is occupied; free and unknown cells elsewhere keep their state. Throws
  // std::invalid_argument for a negative or non-finite radius.
  OccupancyGrid inflated(double radius) const;

  // Marks every cell whose centre lies in the axis-aligned box [lo, hi] as `s`.
  void fillBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, CellState s);

  bool operator==(const OccupancyGrid& o) const = default;

 private:
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double resolution_ = 1.0;
  int width_ = 0, height_ = 0;
  std::vector<CellState> cells_;  // row-major, iy * width + ix
};

// The most cells a grid read from a file may have: the floor map, the clearance map and the
// planner's arrays take about 40 bytes a cell, so about 1 GB (docs/scenario-format.md, "Resource
// bounds"; checked by the scenario and NBV-problem readers before they allocate).
inline constexpr double kMaxGridCells = 25e6;

// Which cells of `grid` (row-major, index iy * width + ix) are free and 4-connected to the free
// cell nearest to start_W; none when the grid has no free cell.
std::vector<bool> reachableCells(const OccupancyGrid& grid, const Eigen::Vector2d& start_W);

}  // namespace asr
