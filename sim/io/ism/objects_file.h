#pragma once
// The objects file of `asr recognize` and `asr predict` (docs/scene-models.md):
//   objects:
//     - {type: Cup, id: "011021054100", position: [x, y, z], orientation: [w, x, y, z]}
// Poses take the scenario format's forms (orientation, rpy or yaw; degrees). `id` may be left out.

#include <string>
#include <vector>

#include "core/geometry/pose.h"
#include "sim/io/yaml/diagnostic.h"

namespace asr::sim {

struct ObjectEntry {
  std::string type;
  std::string id;  // empty when the file gave none
  Pose3 X_WO = Pose3::Identity();
  int line = 0;  // 1-based line of the entry, for messages
};

// Throws ScenarioError (file, line, column, key) for bad YAML, unknown keys, missing type or
// position, NaN or non-unit quaternions.
std::vector<ObjectEntry> loadObjectsFile(const std::string& path);

}  // namespace asr::sim
