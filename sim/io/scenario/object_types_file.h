#pragma once
// A file of object types (docs/recordings.md, "Types file"): one YAML mapping whose only key is
// `object_types:`, a list in the scenario format's object-type keys (docs/scenario-format.md,
// "Object types"), read by the scenario loader's own reader so that both accept the same types.

#include <string>
#include <vector>

#include "core/scenario/scenario.h"
#include "sim/io/yaml/diagnostic.h"

namespace asr::sim {

// Reads the types file at `path`; mesh paths resolve against its directory. Throws ScenarioError
// naming the file, line, column and key of every problem (also for a missing file).
std::vector<ObjectType> loadObjectTypesFile(const std::string& path);

}  // namespace asr::sim
