#pragma once
// A scene model's demonstration as a scenario gives it (docs/scenario-format.md, "Scenes"):
// recorded 6-DoF trajectories per object, or a reference to an original ASR sqlite recording.
// Plain data, so that the ISM's importer (core/ism/scene_demonstration.h) needs nothing else of
// the scenario.

#include <string>
#include <vector>

#include "core/geometry/pose.h"

namespace asr {

// The recorded 6-DoF trajectory of one object in a demonstration: one pose per time step.
struct ObjectTrajectory {
  std::string type;
  std::string id;
  std::vector<Pose3> X_WO;  // per time step
};

// A scene model's demonstration, either given in the file (trajectories) or read from an
// original ASR sqlite recording (`recording_path`, sim/io/ism/ism_sqlite).
struct SceneDemonstration {
  std::string name;
  std::vector<ObjectTrajectory> trajectories;  // all of equal length
  std::string recording_path;                  // absolute; empty when trajectories are given
  std::string recording_pattern;               // pattern name inside the recording
};

}  // namespace asr
