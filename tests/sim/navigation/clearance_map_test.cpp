#include "sim/navigation/clearance_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <limits>
#include <random>

#include "sim/io/scenario/scenario_loader.h"
#include "sim/robot/run_world.h"

namespace asr::sim {
namespace {

// The wavefront as first written (std::deque, std::hypot at every step): the reference that
// ClearanceMap must match bit for bit, since the planner's paths depend on every value.
std::vector<double> referenceClearance(const OccupancyGrid& grid) {
  const int width = grid.width(), height = grid.height();
  const std::size_t n = static_cast<std::size_t>(width) * height;
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<int> nearest(n, -1);
  std::deque<int> queue;
  for (int iy = 0; iy < height; ++iy)
    for (int ix = 0; ix < width; ++ix)
      if (grid.state(ix, iy) != CellState::Free) {
        const int i = iy * width + ix;
        distance[i] = 0;
        nearest[i] = i;
        queue.push_back(i);
      }
  const double res = grid.resolution();
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const int ix = i % width, iy = i / width;
    const int sx = nearest[i] % width, sy = nearest[i] / width;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = ix + dx, ny = iy + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const int j = ny * width + nx;
        const double d = res * std::hypot(double(nx - sx), double(ny - sy));
        if (d < distance[j]) {
          distance[j] = d;
          nearest[j] = nearest[i];
          queue.push_back(j);
        }
      }
  }
  return distance;
}

void expectReference(const OccupancyGrid& grid) {
  const ClearanceMap map(grid);
  const std::vector<double> expected = referenceClearance(grid);
  int differing = 0;
  for (int iy = 0; iy < grid.height(); ++iy)
    for (int ix = 0; ix < grid.width(); ++ix)
      differing += !(map.at(ix, iy) == expected[static_cast<std::size_t>(iy) * grid.width() + ix]);
  EXPECT_EQ(differing, 0);
}

// ClearanceMap looks std::hypot up by the offset's absolute values.
TEST(ClearanceMap, HypotIgnoresTheSigns) {
  int differing = 0;
  for (int a = 0; a < 300; ++a)
    for (int b = 0; b < 300; ++b) {
      const double h = std::hypot(double(a), double(b));
      differing += std::hypot(double(-a), double(b)) != h;
      differing += std::hypot(double(a), double(-b)) != h;
      differing += std::hypot(double(-a), double(-b)) != h;
    }
  EXPECT_EQ(differing, 0);
}

TEST(ClearanceMap, MatchesTheReferenceWavefrontOnTheShippedFloorMaps) {
  MeshLibrary meshes;
  for (const char* name : {"C1", "C2"}) {
    const Scenario s = loadScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const StaticWorld statics(s, meshes);
    for (const Constellation& c : s.constellations) {
      SCOPED_TRACE(std::string(name) + " constellation " + std::to_string(c.number));
      expectReference(buildRunWorld(statics, s, c)->floor);
    }
  }
}

TEST(ClearanceMap, MatchesTheReferenceWavefrontOnRandomMaps) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 30; ++k) {
    const int width = 20 + int(rng() % 150), height = 20 + int(rng() % 150);
    OccupancyGrid grid(Eigen::Vector2d::Zero(), 0.01 + 0.01 * (k % 7), width, height,
                       CellState::Free);
    // A few rectangles and scattered cells, some Unknown.
    for (int r = 0, rects = 1 + int(rng() % 6); r < rects; ++r) {
      const int x0 = int(rng() % width), y0 = int(rng() % height);
      const int x1 = std::min(width, x0 + 1 + int(rng() % 30));
      const int y1 = std::min(height, y0 + 1 + int(rng() % 30));
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) grid.setState(x, y, CellState::Occupied);
    }
    for (int p = 0, points = int(rng() % 40); p < points; ++p)
      grid.setState(int(rng() % width), int(rng() % height),
                    p % 3 ? CellState::Occupied : CellState::Unknown);
    SCOPED_TRACE("map " + std::to_string(k));
    expectReference(grid);
  }
}

TEST(ClearanceMap, IsTheDistanceToTheNearestOccupiedCellCentre) {
  OccupancyGrid grid(Eigen::Vector2d::Zero(), 0.1, 30, 20, CellState::Free);
  grid.setState(5, 5, CellState::Occupied);
  grid.setState(25, 15, CellState::Occupied);
  const ClearanceMap map(grid);
  EXPECT_EQ(map.at(5, 5), 0.0);
  EXPECT_NEAR(map.at(8, 9), 0.5, 1e-12);  // (3, 4) cells away
  EXPECT_NEAR(map.at(20, 15), 0.5, 1e-12);
  EXPECT_NEAR(map.at(0, 19), 0.1 * std::hypot(5, 14), 1e-12);
  // Brute force over every cell.
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 30; ++x) {
      const double expected = 0.1 * std::min(std::hypot(x - 5, y - 5), std::hypot(x - 25, y - 15));
      EXPECT_NEAR(map.at(x, y), expected, 1e-9) << x << ", " << y;
    }
}

TEST(ClearanceMap, UnknownCountsAsOccupiedAndAnEmptyMapIsInfinitelyClear) {
  OccupancyGrid grid(Eigen::Vector2d::Zero(), 0.1, 10, 10, CellState::Free);
  EXPECT_TRUE(std::isinf(ClearanceMap(grid).at(3, 3)));
  grid.setState(0, 0, CellState::Unknown);
  EXPECT_NEAR(ClearanceMap(grid).at(3, 4), 0.5, 1e-12);
  EXPECT_THROW(ClearanceMap(grid).at(10, 0), std::out_of_range);
}

}  // namespace
}  // namespace asr::sim
