#pragma once
// One run written into its output folder, the same for `asr run` and asr_sim.run (docs/python.md):
// the search (sim/search_run.h) with its step pictures drawn as the strategy reports each step,
// then run.json, log.jsonl, overview.png, the contact sheet's pages, replay.html and summary.json
// (docs/rendering.md). Printing is the caller's.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/episode/run_report.h"
#include "core/ism/ism_model.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/io/reports/run_report_json.h"
#include "sim/io/reports/world_summary.h"
#include "sim/render/snapshot_writer.h"
#include "sim/search_run.h"

namespace asr::sim {

struct RunRequest {
  const Scenario& scenario;  // seed, detection profile and question as the run uses them
  const Constellation& constellation;
  const ism::SceneModelSet& models;  // learnt from `scenario`
  std::string strategy;              // a name findStrategy knows
  SnapshotMode snapshots = SnapshotMode::All;
  std::filesystem::path dir;  // the output folder
  bool nbv_problems = false;  // also DIR/nbv-problems/estimate-NNN.yaml
  bool force = false;         // clear an earlier run's outputs from DIR (output_folder.h)
  bool replay = true;         // also DIR/replay.html (sim/replay/replay_page.h)
  SearchOverrides overrides;
  // Called at every transition of the strategy; may throw to end the run (the pictures already
  // queued are written whole, and the exception passes on with nothing else written).
  std::function<void(const TransitionRecord&)> on_transition;
  std::function<void()> before_action;  // before each action: may throw as on_transition
  // The pictures' files (overview, step pictures, contact sheet): PNG and/or SVG, PDF.
  std::vector<FigureFormat> formats{FigureFormat::Png};
};

struct RunFolder {
  RunReport report;
  std::vector<OutputFile> outputs;       // in the order written; paths relative to the folder
  std::optional<SnapshotTiming> timing;  // of the pictures, when any were drawn
};

// Prepares the folder (prepareRunFolder: RunFolderError before the search when it holds another
// run or cannot be written), runs the search and writes the folder (each file atomically,
// after the search).
RunFolder runIntoFolder(const RunRequest& request, MeshLibrary& meshes);

// Constellation `number` of `s` (its first when not given); throws std::invalid_argument
// "PATH: no constellation 9 (the file has 1 2 3)".
const Constellation& chosenConstellation(const Scenario& s, std::optional<int> number);

// Sets the run's question (state_machine.find) to `scenes`; throws std::invalid_argument
// "PATH has no scene 'x' (its scenes: a b)" for a name that is not one of s's scenes.
void setQuestion(Scenario& s, const std::vector<std::string>& scenes);

// What run.json says of the run beside its report.
RunInfo runInfoOf(const RunRequest& request);

}  // namespace asr::sim
