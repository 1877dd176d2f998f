#pragma once
// The one way every reader of a YAML input file opens and parses it (the scenario, types,
// objects, model and NBV problem files, the mesh manifest, the re-read of a variant's source):
// the file is read whole, then parsed with the checks yaml-cpp 0.7 does not do itself (it keeps
// both entries of a key given twice in a mapping and accepts a quoted string cut off by the end
// of the file). A file that cannot be read, syntax errors, duplicate keys, unterminated quoted
// strings, an empty document and extra documents are reported to the sink with their marks and
// key paths (docs/scenario-format.md, "Error messages"), so that every reader rejects the same
// things with the same messages; the readers report the problems of the content to the same
// sink and throw all of them together.

#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/io/yaml/yaml_diagnostics.h"

namespace asr::sim {

// What a kind of input file is called in the messages about the file as a whole.
struct InputKind {
  std::string name;      // with its article: "a scenario file" ("is a directory, not a ...")
  std::string expected;  // what its top level holds: "a mapping of scenario keys"
};

// The bytes of the file at `path`, or nothing when it is a directory or cannot be opened or
// read (reported without a position).
std::optional<std::string> readInputFile(const std::string& path, const InputKind& kind,
                                         DiagnosticSink& sink);

// The first document of `text`, or nothing when the text is not valid YAML, holds no document or
// a document that is empty (`~`, only comments) (each reported). A document with duplicate keys
// is returned as well (the checks of its content can still run); the duplicates are in the sink.
std::optional<YAML::Node> parseYamlDocument(const std::string& text, const InputKind& kind,
                                            DiagnosticSink& sink);

// readInputFile, then parseYamlDocument of its text.
std::optional<YAML::Node> loadYamlDocument(const std::string& path, const InputKind& kind,
                                           DiagnosticSink& sink);

}  // namespace asr::sim
