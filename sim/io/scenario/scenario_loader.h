#pragma once
// Reading a scenario file (format v1, docs/scenario-format.md) into the data model of
// core/scenario/scenario.h: degrees become radians, defaults are applied, mesh and recording
// paths are resolved against the file's directory, generated demonstrations are expanded.
// Every problem found is reported with file, line, column and key path; all of them are
// collected in one pass and thrown together as a ScenarioError.

#include <string>

#include "core/scenario/scenario.h"
#include "sim/io/yaml/diagnostic.h"

namespace asr::sim {

// Loads the scenario file at `path`. Throws ScenarioError (also for a missing or unreadable file).
asr::Scenario loadScenario(const std::string& path);

// Loads a scenario from YAML text as if it were the file `path_for_messages`: messages name
// that path, the default name is its stem and relative paths resolve against its directory.
asr::Scenario loadScenarioFromString(const std::string& yaml_text,
                                     const std::string& path_for_messages);

}  // namespace asr::sim
