#pragma once
// What the replay page of a run draws (docs/rendering.md, "Replay"), as one JSON object: the
// world (room, walls, furniture, the constellation's objects, their meshes), the path the robot
// drove, and per view of the run its view pair, robot, detections and caption; for a strategy
// that reports step records (ASR), each step's predicted poses with their lines of sight, the
// NBV and the scenes' relations as well. Only what the run recorded; no wall times, so the same
// run gives the same bytes.

#include <string>
#include <vector>

#include "core/asr/step_record.h"
#include "core/episode/run_report.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"

namespace asr::sim {

struct ReplayRun {
  const Scenario& scenario;
  const Constellation& constellation;
  const RunReport& report;
  const std::vector<StepRecord>& steps;  // as the strategy reported them; empty for most
  std::string strategy;
  bool oracle = false;  // the strategy saw the ground truth: the page says so
  std::string name;     // of the run: its scenario's, or a batch variant's (variantName)
};

// "C2, constellation 5: asr": the page's title.
std::string replayTitle(const ReplayRun& run);

// The page's data (docs/rendering.md, "Replay" lists its fields). Lengths in metres rounded to
// the millimetre, orientations as [w, x, y, z] quaternions; meshes come from `meshes`.
std::string replayDataJson(const ReplayRun& run, MeshLibrary& meshes);

}  // namespace asr::sim
