#include "sim/render/shape_vertices.h"

#include <cmath>
#include <numbers>

namespace asr::sim {
namespace {

Eigen::Vector3d onPlane(const Eigen::Vector2d& xy, double z) { return {xy.x(), xy.y(), z}; }

Eigen::Vector2d onCircle(const Eigen::Vector2d& centre, double radius, int i, int segments) {
  const double a = 2.0 * std::numbers::pi * i / segments;
  return centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
}

}  // namespace

Vertices frustumEdges(const Frustum& f) {
  const auto c = f.corners();
  Vertices e;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    e.insert(e.end(), {c[i], c[j], c[4 + i], c[4 + j], c[i], c[4 + i]});
  }
  return e;
}

Vertices frustumFaces(const Frustum& f) {
  const auto c = f.corners();
  Vertices t;
  const auto quad = [&](int a, int b, int cc, int d) {
    t.insert(t.end(), {c[a], c[b], c[cc], c[a], c[cc], c[d]});
  };
  quad(0, 1, 2, 3);  // near
  quad(4, 5, 6, 7);  // far
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    quad(i, j, 4 + j, 4 + i);  // sides
  }
  return t;
}

Vertices boxEdges(const OrientedBox& box) {
  const auto c = box.corners();
  Vertices e;
  // Corners differ in one bit along an edge: pair each corner with the ones a set bit above it.
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if ((i & bit) == 0) e.insert(e.end(), {c[i], c[i | bit]});
    }
  }
  return e;
}

void appendDisc(Vertices& triangles, const Eigen::Vector2d& centre, double radius, double z,
                int segments) {
  for (int i = 0; i < segments; ++i) {
    triangles.insert(triangles.end(),
                     {onPlane(centre, z), onPlane(onCircle(centre, radius, i, segments), z),
                      onPlane(onCircle(centre, radius, i + 1, segments), z)});
  }
}

void appendCircle(Vertices& segments_out, const Eigen::Vector2d& centre, double radius, double z,
                  int segments) {
  for (int i = 0; i < segments; ++i) {
    segments_out.insert(segments_out.end(),
                        {onPlane(onCircle(centre, radius, i, segments), z),
                         onPlane(onCircle(centre, radius, i + 1, segments), z)});
  }
}

void appendArrow(Vertices& segments_out, const Eigen::Vector2d& from,
                 const Eigen::Vector2d& direction, double length, double z) {
  if (!(direction.norm() > 0)) return;
  const Eigen::Vector2d d = direction.normalized();
  const Eigen::Vector2d tip = from + length * d;
  const Eigen::Vector2d side(-d.y(), d.x());
  const double head = 0.3 * length;
  segments_out.insert(segments_out.end(),
                      {onPlane(from, z), onPlane(tip, z), onPlane(tip, z),
                       onPlane(tip - head * d + 0.5 * head * side, z), onPlane(tip, z),
                       onPlane(tip - head * d - 0.5 * head * side, z)});
}

}  // namespace asr::sim
