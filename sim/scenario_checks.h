#pragma once
// Checks of a loaded scenario that need its geometry: every mesh loads, and in every
// constellation the robot's start footprint is free and no object sits inside furniture, a wall
// or another object. Diagnostics point at the YAML key through Scenario::source_map.

#include <string>
#include <vector>

#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/io/yaml/diagnostic.h"

namespace asr::sim {

std::vector<Diagnostic> checkScenarioGeometry(const Scenario& scenario, MeshLibrary& meshes);

// Loads a scenario file and runs the geometry checks; throws ScenarioError listing every problem.
Scenario loadCheckedScenario(const std::string& path, MeshLibrary& meshes);

}  // namespace asr::sim
