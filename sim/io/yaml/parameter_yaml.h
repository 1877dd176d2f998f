#pragma once
// The YAML edge of the parameter structs (core/*/..._parameters.h): one reader and one writer
// per struct, shared by the scenario file (parameters.nbv, docs/scenario-format.md) and the NBV
// problem file (nbv:, robot:, docs/nbv.md), both driven by one table of the struct's keys
// (yaml_fields.h). The readers check only the form of each value
// (a number, an integer, a known name) and convert degrees to radians; whether the values are
// valid is the struct's own validate(), whose errors reportParameterErrors places at the keys.

#include <yaml-cpp/yaml.h>

#include "core/common/parameter_check.h"
#include "core/nbv/nbv_parameters.h"
#include "sim/io/yaml/yaml_reader.h"

namespace asr::sim {

// Reports each error at its key inside `section` (the key may be dotted, "navigation.beams") as
// "<section path>.<key>: <message>, got <value>"; a key the file does not give (a default that
// conflicts with a given value) is reported at the nearest mapping that is there. An error at a
// key path that already has a diagnostic (a value of the wrong form) is not repeated.
void reportParameterErrors(YamlReader& reader, const YamlField& section,
                           const ParameterErrors& errors);

// The keys of an `nbv:` mapping. A scenario's also holds `clearance` (a problem file gives the
// inflated robot radius instead).
enum class NbvKeys { ProblemFile, Scenario };

// Reads an `nbv:` mapping into `settings` (keys it does not give keep their value).
void readNbvSettings(YamlReader& reader, const YamlField& field, NbvKeys keys,
                     nbv::NbvSettings& settings);
// Writes the `nbv:` mapping of a problem file (every key but `clearance`), 17 digits.
void writeNbvSettings(YAML::Emitter& out, const nbv::NbvSettings& settings);

// The `robot:` mapping of a problem file: radius (the inflated one), frustum, ptu, mount.
void readNbvHardware(YamlReader& reader, const YamlField& field, nbv::NbvParameters& p);
void writeNbvHardware(YAML::Emitter& out, const nbv::NbvParameters& p);

}  // namespace asr::sim
