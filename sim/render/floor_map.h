#pragma once
// The floor map of a constellation as the simulated robot rasterises it (sim/robot/
// simulated_robot.cpp: the band from 2 cm to the PTU's height, the scenario's grid resolution),
// for the top views of runs whose robot lives inside sim::runSearch.

#include "core/geometry/occupancy_grid.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"

namespace asr::sim {

OccupancyGrid robotFloorMap(const Scenario& scenario, const Constellation& constellation,
                            MeshLibrary& meshes);

}  // namespace asr::sim
