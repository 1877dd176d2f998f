#pragma once
// The floor map (paper Sec. VI-C: "the 2D environment map"), rasterised from the Bullet world:
// a cell is occupied when anything (walls, furniture, objects) overlaps the column above it
// between `z_min` and `z_max`, the height band the robot's body sweeps. The grid covers the room
// plus one ring of cells outside it, which is occupied: the robot must stay in the room even
// where no boundary wall stands.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/occupancy_grid.h"
#include "sim/physics/collision_world.h"

namespace asr::sim {

struct FloorBand {
  double z_min = 0.02;  // m, above the floor (the floor itself is not an obstacle)
  double z_max = 1.5;   // m
};

// Throws std::invalid_argument unless resolution > 0 and 0 <= z_min < z_max.
OccupancyGrid rasterizeFloor(const CollisionWorld& world, const Eigen::Vector2d& room_xy,
                             double resolution, const FloorBand& band);

// rasterizeFloor(world, room_xy, resolution, band) computed from `base`, that of a world whose
// bodies (same shapes, same poses) `world` has too, and whose other bodies lie inside the boxes
// `changed` (world frame, m; e.g. CollisionWorld::objectReach). A box test is true when any one
// body overlaps the box, whatever the others do, so a cell occupied in `base` is occupied in
// `world`, and a cell overlapping no changed box keeps base's state: only the free cells that
// overlap one are tested again (a run's objects on the static floor map, sim/robot/run_world.h).
// Throws what rasterizeFloor throws, and std::invalid_argument when `base` is not a map of that
// room and resolution.
OccupancyGrid patchFloor(const OccupancyGrid& base, const CollisionWorld& world,
                         const Eigen::Vector2d& room_xy, double resolution, const FloorBand& band,
                         const std::vector<Eigen::AlignedBox3d>& changed);

}  // namespace asr::sim
