#pragma once
// One search run kept for the figures (asr figures, docs/rendering.md): the report, every NBV
// step record the ASR loop handed to its observer and the run's world (its floor map for the top
// views). The uninformed search reports no steps; its views are in the report.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/asr/step_record.h"
#include "core/episode/run_report.h"
#include "core/ism/ism_model.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/robot/run_world.h"
#include "sim/search_run.h"

namespace asr::sim {

struct RecordedRun {
  const Scenario* scenario = nullptr;
  const Constellation* constellation = nullptr;
  std::string strategy = "asr";
  RunReport report;
  std::vector<StepRecord> steps;
  std::shared_ptr<const RunWorld> world;  // the one the robot searched in
};

// Runs `strategy` in constellation `number` of `scenario` (sim::runSearch, every draw from
// `seed`) and records its steps. Throws std::invalid_argument for an unknown constellation.
RecordedRun recordRun(const Scenario& scenario, int number, const ism::SceneModelSet& models,
                      const std::string& strategy, std::uint64_t seed, MeshLibrary& meshes);

}  // namespace asr::sim
