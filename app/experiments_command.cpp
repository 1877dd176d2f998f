// `asr experiments [--scenarios DIR] [--seed S] [--aggregation
// weighted_sum|mean_times_inverse_cost|sum_times_inverse_cost] [--detection ideal|original]
// [--out DIR]`: runs ASR (with the NBV reward form --aggregation, docs/nbv.md), ASR as the paper's
// loop (strategy asr-paper, every choice of the paper; it keeps the paper's mean reward) and the
// uninformed search in every constellation of DIR/C1.yaml (1, 2) and DIR/C2.yaml (3, 4, 5) with
// the simulated robot and writes the paper's Tables I-III beside its own numbers, asr, asr-paper
// and the paper side by side, plus every run, as Markdown and CSV (docs/asr-loop.md,
// "Experiments"). Progress on stderr, the paths written on stdout.
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/detection_option.h"
#include "app/scenario_input.h"
#include "app/search_options.h"
#include "sim/io/atomic_file.h"
#include "sim/io/reports/experiment_tables.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/search_run.h"

namespace asr::app {
namespace {

// "original", or "ideal + 2 keys" when the scenario changes keys of its profile.
std::string detectionName(const DetectionSimParams& d) {
  const std::size_t off = keysOffProfile(d).size();
  return toString(d.profile) + (off ? " + " + std::to_string(off) + " keys" : "");
}

struct ExperimentsOptions {
  std::string scenarios = "scenarios";
  std::string detection;  // empty: the scenarios' profiles
  unsigned long long seed = 1;
  SearchOptions search;
  std::string out_dir = "out/experiments";
};

// The paper's constellations (Sec. VII-B/C): 1 and 2 of C1, 3 to 5 of C2.
struct Plan {
  const char* scenario;
  std::vector<int> constellations;
};
const std::vector<Plan> kPlan{{"C1", {1, 2}}, {"C2", {3, 4, 5}}};

int run(const ExperimentsOptions& opt) {
  const sim::SearchOverrides overrides = opt.search.overrides();
  std::vector<sim::ExperimentRun> runs;
  for (const Plan& plan : kPlan) {
    const std::string path =
        (std::filesystem::path(opt.scenarios) / plan.scenario).string() + ".yaml";
    sim::MeshLibrary meshes;
    std::optional<Scenario> loaded = loadScenarioOrReport(path, meshes);
    if (!loaded) return kInvalidInput;
    applyDetectionOption(opt.detection, *loaded);
    const Scenario& s = *loaded;
    const ism::SceneModelSet models = sim::learnScenarioSceneModels(s);
    for (int number : plan.constellations) {
      const Constellation* c = s.findConstellation(number);
      if (c == nullptr) {
        std::cerr << path << ": no constellation " << number << "\n";
        return kInvalidInput;
      }
      // ASR as asr-sim runs it, ASR as the paper's loop, US, and the yardsticks of the scores:
      // the relation-free baseline and the oracle bound.
      for (const char* name : {"asr", "asr-paper", "us", "coverage", "oracle"}) {
        const std::string label = name;
        sim::ExperimentRun r{
            plan.scenario,
            number,
            label,
            opt.seed,
            static_cast<int>(c->objects.size()),
            sim::runSearch(s, *c, models, label, opt.seed, meshes, {}, {}, overrides),
            detectionName(s.simulation.detection)};
        r.scene_presence =
            evaluation::scenePresences(r.report.scenes, c->present_scenes,
                                       s.parameters.state_machine.required_scene_confidence);
        std::cerr << "asr experiments: " << r.scenario << " constellation " << number << " "
                  << r.strategy << ": " << outcomeName(r.report.outcome) << ", "
                  << r.report.views.size() << " views, " << r.report.found.size() << "/"
                  << r.objects << " objects, " << r.report.sim_time_s << " s simulated, "
                  << r.report.wall_time_s << " s wall\n";
        runs.push_back(std::move(r));
      }
    }
  }
  const sim::ExperimentTables tables = sim::experimentTables(runs);
  const std::filesystem::path dir = opt.out_dir;
  std::filesystem::create_directories(dir);
  const std::vector<std::pair<const char*, const std::string*>> files{
      {"experiments.md", &tables.markdown}, {"table1.csv", &tables.table1_csv},
      {"table2.csv", &tables.table2_csv},   {"table3.csv", &tables.table3_csv},
      {"loops.csv", &tables.loops_csv},     {"scores.csv", &tables.scores_csv},
      {"runs.csv", &tables.runs_csv},       {"steps.csv", &tables.steps_csv}};
  for (const auto& [name, content] : files) {
    sim::writeFileAtomically((dir / name).string(), *content);
    std::cout << (dir / name).string() << "\n";
  }
  return kOk;
}

}  // namespace

void addExperimentsCommand(CLI::App& cli, int& exit_code) {
  auto* cmd = cli.add_subcommand(
      "experiments",
      "Run ASR, the paper's loop and the uninformed search in constellations 1-5 and write the "
      "paper's Tables I-III");
  auto opt = std::make_shared<ExperimentsOptions>();
  cmd->add_option("--scenarios", opt->scenarios,
                  "Folder with C1.yaml and C2.yaml (default: scenarios)");
  cmd->add_option("--seed", opt->seed, "Seed of every run (default: 1)");
  addSearchOptions(cmd, opt->search, false);
  addDetectionOption(cmd, opt->detection);
  cmd->add_option("--out,-o", opt->out_dir, "Output folder (default: out/experiments)");
  cmd->callback([opt, &exit_code] {
    try {
      exit_code = run(*opt);
    } catch (const std::exception& e) {
      std::cerr << "asr experiments: " << e.what() << "\n";
      exit_code = kRuntimeFailure;
    }
  });
}

}  // namespace asr::app
