// fittedView: every point in the frame, and the frame filled (no sphere margins), for flat,
// tall and tiny point sets seen along C2's overview direction (framedView's own tests are in
// tests/sim/render/overview_test.cpp).
#include "sim/figures/views_overview.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>

namespace asr::sim {
namespace {

struct ImageBox {
  double x_min = 9, x_max = -9, y_min = 9, y_max = -9;
};

// The points' extent in normalised image coordinates of `v` (the frame is [-1, 1]^2).
ImageBox imageOf(const std::vector<Eigen::Vector3d>& points, const OverviewView& v, double aspect) {
  const Eigen::Vector3d forward = (v.target_W - v.eye_W).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const double tan_y = std::tan(v.fovy / 2), tan_x = aspect * tan_y;
  ImageBox box;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = p - v.eye_W;
    const double depth = q.dot(forward);
    EXPECT_GT(depth, 0.05);
    const double x = q.dot(right) / (depth * tan_x), y = q.dot(up) / (depth * tan_y);
    box = {std::min(box.x_min, x), std::max(box.x_max, x), std::min(box.y_min, y),
           std::max(box.y_max, y)};
  }
  return box;
}

TEST(FittedView, PointsFillTheFrameWithAThinMargin) {
  OverviewView base;
  base.eye_W = {5.0, -3.0, 7.5};
  base.target_W = {5.0, 4.0, 0.5};
  base.fovy = 60 * M_PI / 180;
  const std::vector<std::vector<Eigen::Vector3d>> sets{
      {{0, 0, 0}, {10, 0, 0}, {0, 8, 0}, {10, 8, 0}},                   // a room's floor
      {{3, 6, 0}, {3.5, 6.2, 0.75}, {2.8, 5.4, 1.4}, {3.2, 7.0, 1.0}},  // robot and frustum
      {{7.3, 1.9, 0.75}, {7.45, 1.85, 0.75}, {2.0, 1.8, 0.0}}};         // far apart, low
  for (const auto& [width, height] : {std::pair{1600, 1000}, std::pair{800, 1000}}) {
    const double aspect = static_cast<double>(width) / height;
    for (const auto& points : sets) {
      const OverviewView v = fittedView(points, base, width, height);
      EXPECT_NEAR(v.fovy, base.fovy, 1e-12);
      // The same direction as the base view.
      EXPECT_GT((v.target_W - v.eye_W).normalized().dot((base.target_W - base.eye_W).normalized()),
                1 - 1e-9);
      const ImageBox b = imageOf(points, v, aspect);
      EXPECT_GE(b.x_min, -1.0);
      EXPECT_LE(b.x_max, 1.0);
      EXPECT_GE(b.y_min, -1.0);
      EXPECT_LE(b.y_max, 1.0);
      // As close as fits: a point touches the margin (3 % of the shorter side), where a
      // bounding sphere leaves about half of the frame empty.
      EXPECT_GT(std::max({-b.x_min, b.x_max, -b.y_min, b.y_max}), 0.93)
          << b.x_min << " " << b.x_max << " " << b.y_min << " " << b.y_max;
    }
  }
}

TEST(FittedView, ATinySetIsFramedWithHalfAMetreRound) {
  OverviewView base;
  base.eye_W = {0, -5, 5};
  base.target_W = {0, 0, 0};
  const OverviewView v = fittedView({{1, 1, 0.5}}, base, 1600, 1000);
  const ImageBox b = imageOf({{1.5, 1, 0.5}, {0.5, 1, 0.5}}, v, 1.6);  // 0.5 m either side
  EXPECT_GE(b.x_min, -1.0);
  EXPECT_LE(b.x_max, 1.0);
  // And no farther than that needs: the half-metre surroundings span most of the frame.
  EXPECT_GT(std::max({-b.x_min, b.x_max, -b.y_min, b.y_max}), 0.5);
  EXPECT_LT((v.eye_W - Eigen::Vector3d(1, 1, 0.5)).norm(), 3.0);
}

}  // namespace
}  // namespace asr::sim
