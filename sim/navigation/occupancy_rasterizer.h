#pragma once
// The floor map (paper Sec. VI-C: "the 2D environment map"), rasterised from the Bullet world:
// a cell is occupied when anything (walls, furniture, objects) overlaps the column above it
// between `z_min` and `z_max`, the height band the robot's body sweeps. The grid covers the room
// plus one ring of cells outside it, which is occupied: the robot must stay in the room even
// where no boundary wall stands.

#include <Eigen/Core>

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

}  // namespace asr::sim
