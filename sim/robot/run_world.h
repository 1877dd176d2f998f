#pragma once
// The world of one run, built once and shared: the Bullet collision world of a constellation
// (sim/physics/collision_world.h) and the floor map the simulated robot rasterises from it. The
// robot plans, drives and detects in it, the step pictures draw its map and summary.json
// describes it, so `asr run` builds one Bullet world, not one per user. Immutable once built;
// Bullet's queries are not thread-safe, so one run's world serves one thread. Runs of one
// scenario build theirs from one StaticWorld (sim/robot/static_world.h), which they share.

#include <memory>

#include "core/geometry/occupancy_grid.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/physics/collision_world.h"
#include "sim/robot/static_world.h"

namespace asr::sim {

struct RunWorld {
  std::unique_ptr<const CollisionWorld> collision;
  OccupancyGrid floor;  // robotFloorMap(scenario, *collision)
};

// The floor map of `world` as the robot sees it: the band from 2 cm to the PTU's height, at the
// scenario's grid resolution, not inflated (the NBV search and the planner inflate it).
OccupancyGrid robotFloorMap(const Scenario& scenario, const CollisionWorld& world);

// Builds the collision world of `constellation` and its floor map, from scratch. Throws
// MeshLoadError when a mesh cannot be loaded.
std::shared_ptr<const RunWorld> buildRunWorld(const Scenario& scenario,
                                              const Constellation& constellation,
                                              MeshLibrary& meshes);

// The same world from the shapes and the floor map of `statics` (built from `scenario`): the
// collision world references the shared shapes, and only the free cells of the static floor map
// within an object's reach (CollisionWorld::objectReach) are tested again, so the result is
// exactly the one above. Safe to call from several threads with one `statics`. Throws
// std::invalid_argument for an object type the scenario does not define or a `statics` of another
// floor grid.
std::shared_ptr<const RunWorld> buildRunWorld(const StaticWorld& statics, const Scenario& scenario,
                                              const Constellation& constellation);

}  // namespace asr::sim
