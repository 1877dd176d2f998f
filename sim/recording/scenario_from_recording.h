#pragma once
// `asr scenario from-recording` (docs/recordings.md): a runnable scenario from a recording of the
// original ASR system. Scenes are the recording's patterns (as `recording:` entries, learnt from
// the recording itself); object types come from a types file (sim/io/scenario/object_types_file.h);
// the world is inferred from where the objects stand (core/world/support_inference.h) inside a room
// with space for the robot around it; constellation k holds pattern k's objects at one recorded
// set, with a robot start from which the first detection finds one of them.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/assets/mesh_loader.h"

namespace asr::sim {

// Bad input: a recording that is not one or holds no pattern, an unknown scene, a set out of
// range, a types file that fails validation. The message names the file (and the line for the
// types file), one problem per line.
class FromRecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FromRecordingOptions {
  std::string recording;            // the .sqlite file
  std::vector<std::string> scenes;  // pattern names; empty: all, in the recording's order
  std::string types_file;           // `object_types:` file
  std::optional<int> set;           // index into each pattern's sets; default: the last
  std::string output;               // where the scenario will be written (paths relative to it)
  std::string command;              // the command line, for the header comment
};

struct FromRecordingResult {
  std::string yaml;                   // validated: loads and passes the geometry checks
  std::vector<std::string> warnings;  // e.g. types the types file lacks
};

// The types file shipped for the original's story_1 objects (assets/asr-objects.yaml).
std::string defaultObjectTypesFile();

// The half edge of the box given to a type the types file lacks (centred on its origin).
inline constexpr double kDefaultBoxHalfEdge = 0.05;

// Throws FromRecordingError for bad input, std::runtime_error when no valid scenario results
// (e.g. no start from which an object of a constellation can be detected).
FromRecordingResult scenarioFromRecording(const FromRecordingOptions& options, MeshLibrary& meshes);

}  // namespace asr::sim
