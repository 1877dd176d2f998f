#pragma once
// NBV problem files (docs/nbv.md, "Problem file"): predicted poses with their types and lines of
// sight, the current robot configuration, the occupancy grid, and the frustum, PTU, mount and
// NBV parameters. Angles are degrees in the file, radians inside.

#include <string>

#include "core/nbv/nbv_estimator.h"

namespace asr::sim {

// Reads a problem; throws ScenarioError (sim/io/yaml/diagnostic.h) listing every problem with
// file, line, column and key path (also for a file that cannot be read).
nbv::NbvProblem loadNbvProblem(const std::string& path);
nbv::NbvProblem parseNbvProblem(const std::string& yaml_text, const std::string& file_name);

// The YAML text of a problem (17 significant digits); parsing it gives p back up to the rounding
// of the degree and quaternion conversions (about 1e-15).
std::string nbvProblemYaml(const nbv::NbvProblem& problem);
// Writes it atomically; throws std::runtime_error on failure.
void saveNbvProblem(const nbv::NbvProblem& problem, const std::string& path);

}  // namespace asr::sim
