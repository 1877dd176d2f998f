#pragma once
// The furniture surfaces objects can stand on, and points spread over them: what the uninformed
// search plans its tour for (docs/asr-loop.md, "Uninformed search"). Only the map is used, never
// an object pose. Table and box tops, every shelf board and the shelf's top count; mesh furniture
// does not (core does not know its shape).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.h"
#include "core/world/world.h"

namespace asr {

struct SupportSurface {
  std::string furniture;                           // owner name
  Pose3 X_WS = Pose3::Identity();                  // centre of the surface, furniture axes
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // extents along S's x and y, m
};

// Every support surface of the world's box, table and shelf furniture, in furniture order (a
// shelf's boards bottom up, then its top).
std::vector<SupportSurface> supportSurfaces(const World& world);

// Points `height` (m) above the surface at the centres of a grid of about `spacing` (m) cells:
// ceil(extent / spacing) cells along each axis, at least one. Throws std::invalid_argument for a
// non-positive spacing or a negative height.
std::vector<Eigen::Vector3d> surfaceSamples(const SupportSurface& surface, double spacing,
                                            double height);

}  // namespace asr
