#include "core/geometry/geodesic_sphere.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace asr {
namespace {

// The 12 vertices and 20 faces of the icosahedron with vertices at the cyclic permutations of
// (0, +-1, +-phi).
std::vector<Eigen::Vector3d> icosahedronVertices() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v;
  for (double a : {-1.0, 1.0}) {
    for (double b : {-phi, phi}) {
      v.emplace_back(0, a, b);
      v.emplace_back(a, b, 0);
      v.emplace_back(b, 0, a);
    }
  }
  for (auto& p : v) p.normalize();
  return v;
}

// Faces found as the triples of mutually neighbouring vertices, so no table can be mistyped.
std::vector<std::array<int, 3>> icosahedronFaces(const std::vector<Eigen::Vector3d>& v) {
  const double edge_dot = std::cos(kIcosahedronEdgeAngle);
  const auto neighbours = [&](int i, int j) { return std::abs(v[i].dot(v[j]) - edge_dot) < 1e-9; };
  std::vector<std::array<int, 3>> faces;
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        if (neighbours(i, j) && neighbours(j, k) && neighbours(i, k)) faces.push_back({i, j, k});
  return faces;
}

bool lexLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

}  // namespace

std::vector<Eigen::Vector3d> geodesicSphere(int frequency) {
  if (frequency < 1) throw std::invalid_argument("geodesicSphere: frequency must be >= 1");
  const auto v = icosahedronVertices();
  std::vector<Eigen::Vector3d> points;
  for (const auto& f : icosahedronFaces(v)) {
    for (int i = 0; i <= frequency; ++i) {
      for (int j = 0; i + j <= frequency; ++j) {
        const int k = frequency - i - j;
        points.push_back((i * v[f[0]] + j * v[f[1]] + k * v[f[2]]).normalized());
      }
    }
  }
  // Points on shared edges were made once per face; they agree to rounding, so sort and merge
  // within a tolerance far below the smallest spacing.
  std::sort(points.begin(), points.end(), lexLess);
  std::vector<Eigen::Vector3d> unique;
  for (const auto& p : points) {
    const bool seen = std::any_of(unique.begin(), unique.end(),
                                  [&](const Eigen::Vector3d& q) { return (p - q).norm() < 1e-9; });
    if (!seen) unique.push_back(p);
  }
  return unique;
}

int geodesicFrequencyFor(double spacing) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw std::invalid_argument("geodesicFrequencyFor: spacing must be > 0 and finite");
  return std::max(1, static_cast<int>(std::ceil(kIcosahedronEdgeAngle / spacing - 1e-9)));
}

}  // namespace asr
