#pragma once
// The JSON summary that `asr run` writes beside the overview picture (README: outputs).

#include <string>
#include <vector>

#include "core/episode/run_report.h"
#include "core/scenario/scenario.h"
#include "sim/physics/collision_world.h"

namespace asr::sim {

struct OutputFile {
  std::string role;  // e.g. "overview"
  std::string file;  // relative to the output folder
};

struct RenderInfo {
  std::string gl_version, gl_renderer;
  int width = 0, height = 0, msaa_samples = 1;
  double render_ms = 0;  // drawing overview.png (its PNG is written by the snapshot worker)
};

// A pretty-printed JSON document describing the scenario, the constellation, the built world,
// the renderer, the files written and the run's answer (`answer`: per scene whether it was
// asked, its verdict and presence, as run.json's scenes give them).
std::string worldSummaryJson(const Scenario& scenario, const Constellation& constellation,
                             const CollisionWorld& world, const RenderInfo& render,
                             const std::vector<OutputFile>& outputs,
                             const std::vector<SceneResult>& answer);

}  // namespace asr::sim
