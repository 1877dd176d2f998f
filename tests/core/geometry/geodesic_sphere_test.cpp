#include "core/geometry/geodesic_sphere.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace asr {
namespace {

double nearestAngle(const std::vector<Eigen::Vector3d>& dirs, std::size_t i) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < dirs.size(); ++j)
    if (j != i) best = std::min(best, std::acos(std::clamp(dirs[i].dot(dirs[j]), -1.0, 1.0)));
  return best;
}

TEST(GeodesicSphere, HasTenFSquaredPlusTwoUnitDirections) {
  for (int f = 1; f <= 5; ++f) {
    const auto dirs = geodesicSphere(f);
    EXPECT_EQ(dirs.size(), static_cast<std::size_t>(10 * f * f + 2)) << "frequency " << f;
    for (const auto& d : dirs) EXPECT_NEAR(d.norm(), 1.0, 1e-12);
  }
}

TEST(GeodesicSphere, FrequencyOneIsTheIcosahedron) {
  const auto dirs = geodesicSphere(1);
  for (std::size_t i = 0; i < dirs.size(); ++i)
    EXPECT_NEAR(nearestAngle(dirs, i), kIcosahedronEdgeAngle, 1e-9);
}

TEST(GeodesicSphere, NeighboursAreAboutEdgeAngleOverFrequencyApart) {
  const int f = 4;
  const auto dirs = geodesicSphere(f);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const double a = nearestAngle(dirs, i);
    // Projecting onto the sphere stretches the face centres' triangles a little.
    EXPECT_GT(a, 0.8 * kIcosahedronEdgeAngle / f);
    EXPECT_LT(a, 1.2 * kIcosahedronEdgeAngle / f);
  }
}

TEST(GeodesicSphere, IsSymmetricUnderFlippingAnAxis) {
  const auto dirs = geodesicSphere(3);
  for (int axis = 0; axis < 3; ++axis)
    for (Eigen::Vector3d d : dirs) {
      d[axis] = -d[axis];
      const bool present = std::any_of(dirs.begin(), dirs.end(), [&](const Eigen::Vector3d& e) {
        return (e - d).norm() < 1e-9;
      });
      EXPECT_TRUE(present) << d.transpose();
    }
}

TEST(GeodesicSphere, FrequencyForASpacing) {
  EXPECT_EQ(geodesicFrequencyFor(kIcosahedronEdgeAngle), 1);
  EXPECT_EQ(geodesicFrequencyFor(kIcosahedronEdgeAngle / 2), 2);
  EXPECT_EQ(geodesicFrequencyFor(20.0 * M_PI / 180), 4);  // 63.4 / 20 -> 4 (15.9 deg)
  EXPECT_EQ(geodesicFrequencyFor(4.0), 1);
  EXPECT_THROW(geodesicFrequencyFor(0.0), std::invalid_argument);
  EXPECT_THROW(geodesicFrequencyFor(std::nan("")), std::invalid_argument);
  EXPECT_THROW(geodesicSphere(0), std::invalid_argument);
}

}  // namespace
}  // namespace asr
