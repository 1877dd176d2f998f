#pragma once
// The floor map of a constellation as the simulated robot rasterises it (sim/robot/run_world.h),
// for pictures of runs whose world is not at hand (paper figures, benchmarks). A run that has
// its RunWorld uses RunWorld::floor instead of building the collision world again.

#include "core/geometry/occupancy_grid.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"

namespace asr::sim {

OccupancyGrid robotFloorMap(const Scenario& scenario, const Constellation& constellation,
                            MeshLibrary& meshes);

}  // namespace asr::sim
