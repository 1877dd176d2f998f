#pragma once
// A scenario as YAML text in the format the loader reads (docs/scenario-format.md), for scenarios
// made by a program (`asr scenario from-recording`): the room and its furniture, the object types,
// the robot, scenes that reference recordings, the constellations (with the scenes each holds).
// Lengths in metres with 6 decimals (1 um), angles in degrees; paths relative to the folder the
// file is written to.

#include <filesystem>
#include <string>

#include "core/scenario/scenario.h"

namespace asr::sim {

// `header` is written first as comment lines ("# " prepended to each line). Scenes must reference
// a recording (std::invalid_argument otherwise); the parameters and the simulation section are
// left at their defaults (not written), apart from parameters.seed.
std::string scenarioYaml(const Scenario& s, const std::string& header,
                         const std::filesystem::path& out_dir);

}  // namespace asr::sim
