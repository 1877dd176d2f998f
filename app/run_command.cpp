// `asr run SCENARIO [--constellation N] [--strategy NAME] [--find SCENE[,SCENE]] [--seed S]
// [--snapshots all|final|none] [--aggregation
// weighted_sum|mean_times_inverse_cost|sum_times_inverse_cost]
// [--detection ideal|original] [--replay on|off] [--out DIR]`:
// validates the scenario, learns its scene models, runs the search with the simulated robot in one
// constellation (with the NBV reward form --aggregation, docs/nbv.md) and writes DIR/run.json and
// DIR/log.jsonl (every transition), plus DIR/overview.png and DIR/summary.json (DIR defaults to
// out/<scenario-name>). With --snapshots all (default) the pictures of every NBV step go to
// DIR/snapshots/ as the loop reaches it and DIR/contact-sheet-N.png shows them in order, six a
// page; with final, only the last step's; DIR/replay.html shows the run in 3-D unless --replay
// off (docs/rendering.md). A folder holding another run is refused (exit 2) unless --force, which
// clears that run's outputs first; a folder that cannot be written is refused before the search
// (sim/run/output_folder.h). Progress goes to stderr, one line per transition; the paths written
// to stdout. SIGINT or SIGTERM stops the run after its current state with exit 130, writing none
// of the three files (pictures already drawn are whole).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "app/detection_option.h"
#include "app/interrupt.h"
#include "app/scenario_input.h"
#include "app/search_options.h"
#include "app/strategy_options.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/run/output_folder.h"
#include "sim/run/run_folder.h"

namespace asr::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::optional<int> constellation;
  std::optional<unsigned long long> seed;
  std::string strategy = "asr";
  std::string snapshots = "all";
  std::string detection;          // empty: the scenario's profile
  std::vector<std::string> find;  // the question's scenes; empty: the scenario's
  bool nbv_problems = false;
  bool force = false;
  std::string replay = "on";
  std::string formats = "png";
  SearchOptions search;
  std::string out_dir;
};

// Thrown by the progress observer when SIGINT or SIGTERM arrived: leaves the loop between two
// states.
struct RunInterrupted {};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void printProgress(const TransitionRecord& t) {
  char times[64];
  std::snprintf(times, sizeof times, "[%8.1f s sim %7.2f s wall]", t.sim_time_s, t.wall_time_s);
  std::cerr << "asr run: " << times << " " << t.state << " --" << t.outcome << "--> " << t.next
            << (t.detail.empty() ? "" : ": " + t.detail) << "\n";
}

// The share of the command's wall time its own thread spends on pictures (docs/benchmarks.md,
// target: at most half): the renderer's set-up, drawing every picture and the contact sheet, and
// waiting for the PNG writer; the writer's own time runs beside the loop.
void printSnapshotTiming(const sim::SnapshotTiming& t, double command_wall_s) {
  char line[320];
  std::snprintf(line, sizeof line,
                "asr run: pictures: %d steps, %.2f s set-up + %.2f s drawing + %.2f s waiting for "
                "the PNG writer = %.0f %% of the command's %.2f s wall (the writer thread worked "
                "%.2f s beside the loop)\n",
                t.steps, t.setup_s, t.render_s, t.wait_s,
                100.0 * t.callerSeconds() / command_wall_s, command_wall_s, t.encode_s);
  std::cerr << line;
}

// "asr run: answer: S1 present (presence 1), S2 absent (0.01)": what the run answers, for the
// scenes of its question (docs/asr-loop.md, "Questions and answers").
void printAnswer(const RunReport& report) {
  std::string line;
  for (const SceneResult& s : report.scenes) {
    if (!s.asked) continue;
    char presence[32] = "";
    if (s.presence) std::snprintf(presence, sizeof presence, " (presence %.3g)", *s.presence);
    line += (line.empty() ? "" : ", ") + s.name + " " +
            (s.verdict    ? toString(*s.verdict)
             : s.complete ? "complete"
                          : "incomplete") +
            presence;
  }
  std::cerr << "asr run: answer: " << line << "\n";
}

int run(const RunOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  std::string strategy;
  try {
    strategy = strategyOf(opt.strategy, opt.search);
  } catch (const std::invalid_argument& e) {
    std::cerr << "asr run: " << e.what() << "\n";
    return kInvalidInput;
  }
  sim::MeshLibrary meshes;
  std::optional<Scenario> loaded = loadScenarioOrReport(opt.scenario, meshes);
  if (!loaded) return kInvalidInput;
  Scenario& s = *loaded;
  if (opt.seed) s.parameters.seed = *opt.seed;
  applyDetectionOption(opt.detection, s);
  const Constellation* c = nullptr;
  try {
    if (!opt.find.empty()) sim::setQuestion(s, opt.find);
  } catch (const std::invalid_argument& e) {
    std::cerr << "asr run: --find: " << e.what() << "\n";
    return kInvalidInput;
  }
  try {
    c = &sim::chosenConstellation(s, opt.constellation);
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return kInvalidInput;
  }

  const ism::SceneModelSet models = sim::learnScenarioSceneModels(s);
  const std::filesystem::path dir = opt.out_dir.empty() ? "out/" + s.name : opt.out_dir;
  sim::RunRequest request{s,
                          *c,
                          models,
                          strategy,
                          sim::parseSnapshotMode(opt.snapshots),
                          dir,
                          opt.nbv_problems,
                          opt.force,
                          opt.replay == "on",
                          opt.search.overrides(),
                          {},
                          {},
                          sim::parseFigureFormats(opt.formats)};
  installInterruptHandlers();  // Ctrl-C ends the run after the state it is in
  request.on_transition = [](const TransitionRecord& t) {
    printProgress(t);
    if (interrupted()) throw RunInterrupted{};
  };
  std::optional<sim::RunFolder> folder;
  try {
    folder = sim::runIntoFolder(request, meshes);
  } catch (const sim::RunFolderError& e) {
    std::cerr << "asr run: " << e.what() << "\n";
    return kInvalidInput;
  } catch (const RunInterrupted&) {
    std::cerr << "asr run: interrupted; run.json, log.jsonl and summary.json not written (the "
                 "step pictures drawn so far are in "
              << (dir / "snapshots").string() << ")\n";
    return kInterrupted;
  }
  const RunReport& report = folder->report;

  if (folder->timing) printSnapshotTiming(*folder->timing, msSince(t_start) / 1e3);
  if (folder->timing && folder->timing->steps == 0)
    std::cerr << "asr run: " << strategy
              << " records no NBV steps, so there are no step pictures and no contact sheet "
                 "(overview.png shows the start; every view is in run.json's view_log; "
                 "docs/strategies.md)\n";
  int complete = 0;
  for (const auto& scene : report.scenes) complete += scene.complete;
  std::cerr << "asr run: " << s.name << " constellation " << c->number << ": "
            << outcomeName(report.outcome) << " after " << report.views.size() << " views, "
            << complete << "/" << report.scenes.size() << " scenes complete, "
            << report.found.size() << " objects found, " << report.sim_time_s << " s simulated, "
            << report.wall_time_s << " s wall\n";
  printAnswer(report);
  for (const auto& o : folder->outputs) std::cout << (dir / o.file).string() << "\n";
  return kOk;
}

}  // namespace

void addRunCommand(CLI::App& cli, int& exit_code) {
  auto* cmd =
      cli.add_subcommand("run", "Run active scene recognition in a scenario and write its outputs");
  auto opt = std::make_shared<RunOptions>();
  cmd->add_option("scenario", opt->scenario, "Scenario YAML file")->required();
  cmd->add_option("--constellation,-c", opt->constellation,
                  "Constellation number (default: the first in the file)");
  cmd->add_option("--strategy", opt->strategy, "Search strategy (default asr):" + strategyHelp())
      ->check(CLI::IsMember(strategyNameList()));
  cmd->add_option("--find", opt->find,
                  "The question: the scenes to decide, present or absent (comma-separated); the "
                  "run stops when each is recognised or judged absent (default: the scenario's "
                  "state_machine.find, else every scene; docs/asr-loop.md)")
      ->delimiter(',');
  cmd->add_option("--seed", opt->seed, "Seed of every random draw (default: the file's)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--snapshots", opt->snapshots,
                  "Pictures: all (default), final or none (run.json and log.jsonl only)")
      ->check(CLI::IsMember({"all", "final", "none"}));
  cmd->add_option("--replay", opt->replay,
                  "DIR/replay.html, the run in 3-D in a browser: on (default) or off "
                  "(docs/rendering.md#replay)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--format", opt->formats,
                  "Files of every picture (overview, step pictures, contact sheet), "
                  "comma-separated from png, svg, pdf (default: png; docs/rendering.md)")
      ->check([](const std::string& list) {
        try {
          sim::parseFigureFormats(list);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
      });
  cmd->add_flag("--nbv-problems", opt->nbv_problems,
                "Also write every NBV estimation's problem to DIR/nbv-problems/estimate-NNN.yaml, "
                "to replay a step with asr nbv (docs/nbv.md)");
  cmd->add_flag("--force", opt->force,
                "Clear an earlier run's outputs from the output folder first (without it a "
                "folder holding another run is refused)");
  addSearchOptions(cmd, opt->search);
  addDetectionOption(cmd, opt->detection);
  cmd->add_option("--out,-o", opt->out_dir, "Output folder (default: out/<scenario-name>)");
  cmd->callback([opt, &exit_code] {
    try {
      exit_code = run(*opt);
    } catch (const std::exception& e) {
      std::cerr << "asr run: " << e.what() << "\n";
      exit_code = kRuntimeFailure;
    }
  });
}

}  // namespace asr::app
