#pragma once
// Vertex lists of the simple shapes the step pictures draw with Renderer::drawLines (segment
// endpoints pairwise) and drawTriangles (vertices in threes): frustums, wire boxes, discs,
// circles and arrows. World frame, metres.

#include <vector>

#include <Eigen/Core>

#include "core/geometry/frustum.h"
#include "core/geometry/oriented_box.h"

namespace asr::sim {

using Vertices = std::vector<Eigen::Vector3d>;

// The 12 edges of a frustum (near rectangle, far rectangle, four side edges).
Vertices frustumEdges(const Frustum& frustum);
// Its six faces as 12 triangles.
Vertices frustumFaces(const Frustum& frustum);
// The 12 edges of a box.
Vertices boxEdges(const OrientedBox& box);

// Appends a horizontal disc (a fan of `segments` triangles) at height z.
void appendDisc(Vertices& triangles, const Eigen::Vector2d& centre, double radius, double z,
                int segments = 12);
// Appends a horizontal circle as `segments` line segments at height z.
void appendCircle(Vertices& segments_out, const Eigen::Vector2d& centre, double radius, double z,
                  int segments = 32);
// Appends a horizontal arrow from `from` along `direction` (need not be unit) of `length`, with
// a head of two strokes; nothing for a zero direction.
void appendArrow(Vertices& segments_out, const Eigen::Vector2d& from,
                 const Eigen::Vector2d& direction, double length, double z);

}  // namespace asr::sim
