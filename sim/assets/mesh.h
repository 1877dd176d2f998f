#pragma once
// A triangle mesh in metres, in its object frame with z up (after unit and up-axis handling).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace asr::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  // metres, object frame, z up
  std::vector<Eigen::Vector3f> normals;    // unit, one per position
  std::vector<std::uint32_t> indices;      // three per triangle
  // Per-vertex colours from the file, if it had them (else empty: the caller colours it).
  std::vector<Eigen::Vector4f> colors;

  std::size_t triangleCount() const { return indices.size() / 3; }
  Eigen::Vector3f minCorner() const;  // axis-aligned bounds; zero for an empty mesh
  Eigen::Vector3f maxCorner() const;
  Eigen::Vector3f extents() const { return maxCorner() - minCorner(); }
};

// An axis-aligned box of full extents `size`, centred on the origin, with flat normals.
TriangleMesh makeBoxMesh(const Eigen::Vector3f& size);

}  // namespace asr::sim
