// Spiral orientations and hexagon grids (docs/original-system.md, NBV orientations, NBV candidate
// positions).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/nbv/candidate_sampling.h"

namespace asr::nbv {
namespace {

TEST(Spiral, UnitAxesAndTheReferenceCountWithinThePtuLimits) {
  const auto all = spiralOrientations(384);
  ASSERT_EQ(all.size(), 384u);
  EXPECT_NEAR(all[0].axis.z(), 1.0 - 1.0 / 384, 1e-12);
  for (const auto& s : all) EXPECT_NEAR(s.axis.norm(), 1.0, 1e-12);
  PanTiltUnit ptu;  // tilt -45 .. 25 deg
  EXPECT_EQ(reachableOrientations(384, ptu).size(), 217u);
  EXPECT_EQ(reachableOrientations(128, ptu).size(), 72u);
  ptu.tilt_max = degToRad(45);
  EXPECT_EQ(reachableOrientations(384, ptu).size(), 272u);
}

TEST(HexGrid, ReferenceCountsForATenMetreMap) {
  std::vector<Eigen::Vector2d> grid;
  hexGrid({5, 5}, 1.0, 0.15, 0.382, {10, 10}, grid);
  EXPECT_EQ(grid.size(), 12325u);
  EXPECT_EQ(grid.front(), Eigen::Vector2d(5, 5));
  hexGrid({5, 5}, 0.5, 0.15, 0.382, {10, 10}, grid);
  EXPECT_EQ(grid.size(), 5513u);
}

TEST(HexGrid, NeighboursAreOneHexagonRadiusApart) {
  std::vector<Eigen::Vector2d> grid;
  hexGrid({0, 0}, 1.0, 0.2, 0.382, {2, 2}, grid);
  double nearest = 1e9;
  for (std::size_t i = 2; i < grid.size(); ++i)
    nearest = std::min(nearest, (grid[i] - grid[1]).norm());
  EXPECT_NEAR(nearest, 0.2, 1e-12);
  EXPECT_NEAR(hexRadius(0.25, 0.2, 0.5), 0.1, 1e-15);
}

TEST(HexGrid, LatticeCoversTheBox) {
  std::vector<Eigen::Vector2d> grid;
  const Eigen::Vector2d lo(0, 0), hi(2, 1);
  const double r = 0.1;
  hexLatticeOver({0.3, 0.3}, r, lo, hi, grid);
  for (const auto& p : grid) {
    EXPECT_GE(p.x(), lo.x());
    EXPECT_LE(p.x(), hi.x());
    EXPECT_GE(p.y(), lo.y());
    EXPECT_LE(p.y(), hi.y());
  }
  // Hexagon vertices: neighbours r apart, none repeated, and every point of the plane within r of
  // one (the hexagons' centres are farthest); r inside the box the nearest one is in the box.
  double closest = 1e9;
  for (std::size_t i = 0; i < grid.size(); ++i)
    for (std::size_t j = i + 1; j < grid.size(); ++j)
      closest = std::min(closest, (grid[i] - grid[j]).norm());
  EXPECT_NEAR(closest, r, 1e-9);
  for (double x = lo.x() + r; x <= hi.x() - r; x += 0.013)
    for (double y = lo.y() + r; y <= hi.y() - r; y += 0.013) {
      double nearest = 1e9;
      for (const auto& p : grid) nearest = std::min(nearest, (p - Eigen::Vector2d(x, y)).norm());
      EXPECT_LE(nearest, r + 1e-9) << x << " " << y;
    }
  // 2 vertices per 2h x 1.5r cell: 2 / (2 * 0.0866 * 0.15) per square metre.
  EXPECT_NEAR(static_cast<double>(grid.size()) / 2.0, 2.0 / (2 * 0.1 * std::cos(kPi / 6) * 0.15),
              8.0);
}

TEST(HexGrid, BoxGridStartsAtTheCentreAndStaysInTheBox) {
  std::vector<Eigen::Vector2d> grid;
  const Eigen::Vector2d centre(1.0, 0.5), lo(0.5, 0.0), hi(1.5, 1.0);
  hexGridInBox(centre, 0.1, lo, hi, grid);
  ASSERT_GT(grid.size(), 10u);
  EXPECT_EQ(grid[0], centre);
  for (std::size_t i = 1; i < grid.size(); ++i) {
    EXPECT_TRUE((grid[i].array() >= lo.array()).all() && (grid[i].array() <= hi.array()).all());
    EXPECT_GT((grid[i] - centre).norm(), 0.049);  // the centre is not repeated
  }
  // Halving the radius and the box side keeps the count (the Doubling rule's steps).
  std::vector<Eigen::Vector2d> finer;
  hexGridInBox(centre, 0.05, centre - 0.25 * (hi - lo), centre + 0.25 * (hi - lo), finer);
  EXPECT_NEAR(static_cast<double>(finer.size()), static_cast<double>(grid.size()),
              0.25 * static_cast<double>(grid.size()));
}

}  // namespace
}  // namespace asr::nbv
