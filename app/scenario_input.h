#pragma once
// Reading the scenario a command works on: loaded and checked as `asr validate` does
// (sim/scenario_checks.h); on bad input every diagnostic goes to stderr, one per line, and the
// command exits with kInvalidInput.

#include <iostream>
#include <optional>
#include <string>

#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/scenario_checks.h"

namespace asr::app {

inline std::optional<Scenario> loadScenarioOrReport(const std::string& path,
                                                    sim::MeshLibrary& meshes) {
  try {
    return sim::loadCheckedScenario(path, meshes);
  } catch (const sim::ScenarioError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
    return std::nullopt;
  }
}

}  // namespace asr::app
