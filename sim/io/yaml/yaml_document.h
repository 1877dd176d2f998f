#pragma once
// Parsing one YAML document with the checks yaml-cpp 0.7 does not do itself: it keeps both
// entries of a key given twice in a mapping and accepts a quoted string cut off by the end of
// the file. Syntax errors, duplicate keys, unterminated quoted strings, an empty input and extra
// documents are reported to the sink with their marks and key paths.

#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/io/yaml/yaml_diagnostics.h"

namespace asr::sim {

// The first document of `text`, or nothing when the text is not valid YAML or holds no
// document (both reported). A document with duplicate keys is returned as well (the checks
// of its content can still run); the duplicates are in the sink.
std::optional<YAML::Node> parseYamlDocument(const std::string& text, DiagnosticSink& sink);

}  // namespace asr::sim
