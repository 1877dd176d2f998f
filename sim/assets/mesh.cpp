#include "sim/assets/mesh.h"

#include <array>

namespace asr::sim {

Eigen::Vector3f TriangleMesh::minCorner() const {
  if (positions.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3f lo = positions.front();
  for (const auto& p : positions) lo = lo.cwiseMin(p);
  return lo;
}

Eigen::Vector3f TriangleMesh::maxCorner() const {
  if (positions.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3f hi = positions.front();
  for (const auto& p : positions) hi = hi.cwiseMax(p);
  return hi;
}

TriangleMesh makeBoxMesh(const Eigen::Vector3f& size) {
  const Eigen::Vector3f half = 0.5f * size;
  TriangleMesh mesh;
  // Four vertices per face (so each face has its own flat normal), two triangles per face.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (const float side : {-1.0f, 1.0f}) {
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = side;
      // (u, v, axis) is a right-handed cyclic order, so walking u then v is counter-clockwise
      // seen from +axis; on the -axis face the same walk is reversed.
      const std::array<Eigen::Vector2f, 4> corners = {Eigen::Vector2f(-1, -1),
                                                      Eigen::Vector2f(1, -1), Eigen::Vector2f(1, 1),
                                                      Eigen::Vector2f(-1, 1)};
      const auto first = static_cast<std::uint32_t>(mesh.positions.size());
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector2f& c = corners[side > 0 ? i : 3 - i];
        Eigen::Vector3f p;
        p[axis] = side * half[axis];
        p[u] = c.x() * half[u];
        p[v] = c.y() * half[v];
        mesh.positions.push_back(p);
        mesh.normals.push_back(normal);
      }
      for (const std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(first + i);
    }
  }
  return mesh;
}

}  // namespace asr::sim
