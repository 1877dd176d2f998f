// Occlusion by found objects (core/nbv/occlusion.h): hiddenBy by hand, and PointOccluders (the
// rater's prepared form with its cone prefilter) against hiddenBy on random eyes and boxes.
#include "core/nbv/occlusion.h"

#include <random>

#include <gtest/gtest.h>

namespace asr::nbv {
namespace {

OrientedBox boxAt(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw = 0) {
  OrientedBox b;
  b.X_WB = Pose3(Eigen::Translation3d(centre) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  b.size = size;
  return b;
}

// A plate 0.5 m in front of the point along -x hides it from an eye at -x; not from the side,
// not from an eye between the point and the plate, and not a point inside the plate itself.
TEST(Occlusion, HiddenByHand) {
  const Eigen::Vector3d x(0, 0, 0.8);
  const std::vector<OrientedBox> plate{boxAt({-0.5, 0, 0.8}, {0.02, 0.3, 0.3})};
  EXPECT_TRUE(hiddenBy(plate, {-1.5, 0, 1.0}, x));
  EXPECT_FALSE(hiddenBy(plate, {0, -1.5, 1.0}, x));
  EXPECT_FALSE(hiddenBy(plate, {-0.3, 0, 0.8}, x));
  EXPECT_FALSE(hiddenBy(plate, {-1.5, 0, 1.0}, {-0.5, 0, 0.8}));
  EXPECT_FALSE(hiddenBy({}, {-1.5, 0, 1.0}, x));
}

TEST(Occlusion, PreparedOccludersAgreeWithHiddenBy) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double reach = 1.8;
  int hidden = 0, clear = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<OrientedBox> boxes;
    for (int k = 0; k < 6; ++k)
      boxes.push_back(
          boxAt({0.6 * u(rng), 0.6 * u(rng), 0.6 * u(rng)},
                {0.05 + 0.2 * (u(rng) + 1), 0.05 + 0.2 * (u(rng) + 1), 0.05 + 0.1 * (u(rng) + 1)},
                3 * u(rng)));
    const Eigen::Vector3d x(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
    const PointOccluders prepared(boxes, x, reach);
    for (int e = 0; e < 50; ++e) {
      Eigen::Vector3d dir(u(rng), u(rng), u(rng));
      if (dir.norm() < 1e-3) continue;
      const Eigen::Vector3d eye = x + dir.normalized() * reach * 0.5 * (u(rng) + 1);
      const bool expected = hiddenBy(boxes, eye, x);
      ASSERT_EQ(prepared.hides(eye), expected) << "trial " << trial << " eye " << e;
      (expected ? hidden : clear)++;
    }
  }
  EXPECT_GT(hidden, 500);
  EXPECT_GT(clear, 500);
}

}  // namespace
}  // namespace asr::nbv
