#pragma once
// A variant of a scenario as YAML (docs/evaluation.md, "Replaying a variant"): its constellation
// in the scenario format, read back through the scenario loader so that a batch runs exactly the
// constellation that the written file holds, and the whole variant scenario file.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/scenario/scenario.h"

namespace asr::sim {

// `c` as one YAML mapping of the `constellations` list: positions and quaternions with 17
// significant digits, angles of the start in degrees, its present scenes always written.
std::string constellationYaml(const Constellation& c);

// The constellation of `constellationYaml` text as the loader of scenario `s` reads it (so
// degrees, quaternions and wrapping are the loader's). Throws ScenarioError, naming
// s.source_path, when `s` would not accept it.
Constellation readConstellationYaml(const Scenario& s, const std::string& yaml_text);

// The scenario file of a variant: the file `s` was read from with its name set to `name`, its
// seed to `seed`, its only constellation the text `constellation_yaml` (constellationYaml's, the
// same text the batch read, so that the file gives the same bits), every mesh and recording path
// rewritten relative to `out_dir` (the folder the file will be written to) and, when `detection`
// is set (the batch's --detection), its `simulation.detection` section replaced by that profile
// alone, so that `asr run` of the file runs the variant exactly. The original file is read again
// as the loader reads it (loadYamlDocument): throws ScenarioError naming it when it can no
// longer be read or parsed.
std::string variantScenarioYaml(const Scenario& s, const std::string& constellation_yaml,
                                const std::string& name, std::uint64_t seed,
                                const std::filesystem::path& out_dir,
                                const std::optional<DetectionProfile>& detection = std::nullopt);

}  // namespace asr::sim
