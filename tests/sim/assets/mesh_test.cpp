#include "sim/assets/mesh.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace asr::sim {
namespace {

TEST(TriangleMesh, EmptyMeshHasZeroBounds) {
  const TriangleMesh mesh;
  EXPECT_EQ(mesh.minCorner(), Eigen::Vector3f::Zero());
  EXPECT_EQ(mesh.maxCorner(), Eigen::Vector3f::Zero());
  EXPECT_EQ(mesh.extents(), Eigen::Vector3f::Zero());
  EXPECT_EQ(mesh.triangleCount(), 0u);
}

TEST(TriangleMesh, BoundsSpanAllPositions) {
  TriangleMesh mesh;
  mesh.positions = {{1, 2, 3}, {-1, 5, 0}, {4, -2, 1}};
  EXPECT_EQ(mesh.minCorner(), Eigen::Vector3f(-1, -2, 0));
  EXPECT_EQ(mesh.maxCorner(), Eigen::Vector3f(4, 5, 3));
  EXPECT_EQ(mesh.extents(), Eigen::Vector3f(5, 7, 3));
}

TEST(MakeBoxMesh, HasFlatFacesAndCentredExtents) {
  const TriangleMesh box = makeBoxMesh({0.2f, 0.4f, 0.6f});
  EXPECT_EQ(box.positions.size(), 24u);
  EXPECT_EQ(box.normals.size(), 24u);
  EXPECT_EQ(box.triangleCount(), 12u);
  EXPECT_TRUE(box.colors.empty());
  EXPECT_TRUE(box.minCorner().isApprox(Eigen::Vector3f(-0.1f, -0.2f, -0.3f)));
  EXPECT_TRUE(box.maxCorner().isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.3f)));
  for (const std::uint32_t i : box.indices) EXPECT_LT(i, box.positions.size());
}

TEST(MakeBoxMesh, NormalsAreUnitOutwardAndMatchTheWinding) {
  const TriangleMesh box = makeBoxMesh({1.0f, 2.0f, 3.0f});
  for (const auto& n : box.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-6f);
  for (std::size_t t = 0; t < box.indices.size(); t += 3) {
    const Eigen::Vector3f& a = box.positions[box.indices[t]];
    const Eigen::Vector3f& b = box.positions[box.indices[t + 1]];
    const Eigen::Vector3f& c = box.positions[box.indices[t + 2]];
    const Eigen::Vector3f n = box.normals[box.indices[t]];
    // Flat: the three corners share one normal, lying in the face plane at distance half size.
    EXPECT_EQ(box.normals[box.indices[t + 1]], n);
    EXPECT_EQ(box.normals[box.indices[t + 2]], n);
    const Eigen::Vector3f centroid = (a + b + c) / 3.0f;
    EXPECT_GT(n.dot(centroid), 0.0f) << "normal points inward at triangle " << t / 3;
    // Counter-clockwise seen from outside: the right-hand normal of the winding is n.
    EXPECT_TRUE((b - a).cross(c - a).normalized().isApprox(n, 1e-5f)) << "triangle " << t / 3;
  }
}

TEST(MakeBoxMesh, CoversEachOfTheSixFacesWithTwoTriangles) {
  const TriangleMesh box = makeBoxMesh(Eigen::Vector3f::Ones());
  int per_direction[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t t = 0; t < box.indices.size(); t += 3) {
    const Eigen::Vector3f& n = box.normals[box.indices[t]];
    Eigen::Index axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    ++per_direction[2 * axis + (n[axis] > 0 ? 1 : 0)];
  }
  for (const int count : per_direction) EXPECT_EQ(count, 2);
}

}  // namespace
}  // namespace asr::sim
