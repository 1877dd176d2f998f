#pragma once
// What every run of one scenario shares, whatever the constellation (docs/simulator.md, "World"):
// the Bullet shapes of the floor, walls and furniture and of every object type
// (sim/physics/world_shapes.h), and the floor map of the static bodies alone. A batch of runs
// builds it once per scenario; buildRunWorld(static_world, scenario, constellation)
// (sim/robot/run_world.h) then adds a constellation's objects. Immutable once built, and holds no
// Bullet world of its own, so any number of threads may build run worlds from one StaticWorld at
// the same time.

#include <memory>

#include "core/geometry/occupancy_grid.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/physics/world_shapes.h"

namespace asr::sim {

class StaticWorld {
 public:
  // Throws MeshLoadError when a mesh (furniture or object type) cannot be loaded.
  StaticWorld(const Scenario& scenario, MeshLibrary& meshes);

  const std::shared_ptr<const WorldShapes>& shapes() const { return shapes_; }
  // robotFloorMap (sim/robot/run_world.h) of a world without objects.
  const OccupancyGrid& floor() const { return floor_; }

 private:
  std::shared_ptr<const WorldShapes> shapes_;
  OccupancyGrid floor_;
};

}  // namespace asr::sim
