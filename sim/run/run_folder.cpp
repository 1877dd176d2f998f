#include "sim/run/run_folder.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "sim/io/atomic_file.h"
#include "sim/io/nbv/nbv_problem_file.h"
#include "sim/replay/replay_page.h"
#include "sim/robot/run_world.h"
#include "sim/run/output_folder.h"

namespace asr::sim {
namespace {

RenderInfo overviewInfo(const Scenario& s, SnapshotWriter& snapshots) {
  const double drawing_s = snapshots.writeOverview();
  const Renderer& r = snapshots.renderer();
  return {r.context().versionString(),
          r.context().rendererString(),
          s.parameters.render.width,
          s.parameters.render.height,
          r.msaaSamples(),
          1e3 * drawing_s};
}

}  // namespace

const Constellation& chosenConstellation(const Scenario& s, std::optional<int> number) {
  if (s.constellations.empty()) throw std::invalid_argument(s.source_path + ": no constellation");
  const int wanted = number.value_or(s.constellations.front().number);
  if (const Constellation* c = s.findConstellation(wanted)) return *c;
  std::ostringstream why;  // a stream: GCC 12 warns falsely on the same string concatenated
  why << s.source_path << ": no constellation " << wanted << " (the file has";
  for (const Constellation& k : s.constellations) why << " " << k.number;
  why << ")";
  throw std::invalid_argument(why.str());
}

void setQuestion(Scenario& s, const std::vector<std::string>& scenes) {
  for (const std::string& name : scenes)
    if (std::none_of(s.scenes.begin(), s.scenes.end(),
                     [&](const SceneDemonstration& d) { return d.name == name; })) {
      std::string held;
      for (const SceneDemonstration& d : s.scenes) held += " " + d.name;
      throw std::invalid_argument(s.source_path + " has no scene '" + name +
                                  "' (its scenes:" + held + ")");
    }
  s.parameters.state_machine.find = scenes;
}

RunInfo runInfoOf(const RunRequest& request) {
  return {request.scenario.name,
          request.constellation.number,
          request.strategy,
          findStrategy(request.strategy).oracle,
          request.scenario.parameters.seed,
          {},
          request.scenario.simulation.detection};
}

RunFolder runIntoFolder(const RunRequest& request, MeshLibrary& meshes) {
  const Scenario& s = request.scenario;
  const Constellation& c = request.constellation;
  const std::filesystem::path& dir = request.dir;
  RunInfo info = runInfoOf(request);  // checks the strategy's name before anything is built
  prepareRunFolder(dir, request.force);
  // One Bullet world for the run: the robot's, the pictures' floor map, summary.json's.
  const std::shared_ptr<const RunWorld> world = buildRunWorld(s, c, meshes);
  std::unique_ptr<SnapshotWriter> snapshots;
  if (request.snapshots != SnapshotMode::None) {
    snapshots = std::make_unique<SnapshotWriter>(s, c, meshes, world->floor,
                                                 searchParameters(s, request.overrides).nbv,
                                                 dir.string(), request.formats);
  }
  std::optional<StepRecord> last_step;
  std::vector<StepRecord> steps;  // for the replay: records share their clouds, copies are cheap
  AsrCallbacks callbacks;
  callbacks.on_transition = request.on_transition;
  callbacks.before_action = request.before_action;
  callbacks.on_step = [&](const StepRecord& step) {
    if (request.snapshots == SnapshotMode::All) snapshots->writeStep(step);
    if (request.snapshots == SnapshotMode::Final) last_step = step;
    if (request.replay) steps.push_back(step);
  };
  // NBV problems are written as they are posed (atomically, one file each), like the pictures.
  if (request.nbv_problems) {
    std::filesystem::create_directories(dir / "nbv-problems");
    callbacks.on_nbv_problem = [&](int estimate, const nbv::NbvProblem& problem) {
      char name[32];
      std::snprintf(name, sizeof name, "estimate-%03d.yaml", estimate);
      saveNbvProblem(problem, (dir / "nbv-problems" / name).string());
    };
  }
  RunFolder out;
  try {
    out.report = runSearch(s, c, request.models, request.strategy, s.parameters.seed, world, meshes,
                           callbacks, {}, request.overrides);
  } catch (...) {
    if (snapshots) snapshots->finish();  // the step pictures in flight are written whole
    throw;
  }
  const RunReport& report = out.report;

  std::filesystem::create_directories(dir);
  out.outputs = {{"run", "run.json"}, {"log", "log.jsonl"}};
  RenderInfo render;
  if (snapshots) {
    render = overviewInfo(s, *snapshots);
    for (const FigureFormat f : request.formats)
      out.outputs.push_back({"overview", std::string("overview.") + extensionOf(f)});
    if (last_step) snapshots->writeStep(*last_step);
    snapshots->finish();
    if (snapshots->timing().steps > 0) {
      for (const std::string& page : snapshots->writeContactSheets())
        out.outputs.push_back({"contact_sheet", std::filesystem::path(page).filename().string()});
    }
    const SnapshotTiming& t = snapshots->timing();
    info.pictures = {t.steps, t.setup_s, t.render_s, t.encode_s, t.wait_s};
    out.timing = t;
  }
  if (request.replay) {
    writeReplay(dir / "replay.html", {s, c, report, steps, request.strategy, info.oracle, s.name},
                meshes);
    out.outputs.push_back({"replay", "replay.html"});
  }
  out.outputs.push_back({"summary", "summary.json"});
  writeFileAtomically((dir / "log.jsonl").string(), transitionLogJsonl(report));
  writeFileAtomically((dir / "run.json").string(), runReportJson(report, info));
  writeFileAtomically(
      (dir / "summary.json").string(),
      worldSummaryJson(s, c, *world->collision, render, out.outputs, report.scenes));
  return out;
}

}  // namespace asr::sim
