// `asr run SCENARIO`: validates the scenario, builds the world of one constellation and writes
// DIR/overview.png and DIR/summary.json (DIR defaults to out/<scenario-name>).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "sim/io/atomic_file.h"
#include "sim/io/world_summary.h"
#include "sim/physics/collision_world.h"
#include "sim/render/image_io.h"
#include "sim/render/overview.h"
#include "sim/scenario_checks.h"

namespace asr::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::optional<int> constellation;
  std::optional<unsigned long long> seed;
  std::string out_dir;
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int run(const RunOptions& opt) {
  sim::MeshLibrary meshes;
  Scenario s;
  try {
    s = sim::loadCheckedScenario(opt.scenario, meshes);
  } catch (const sim::ScenarioError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
    return kInvalidInput;
  }
  if (opt.seed) s.parameters.seed = *opt.seed;

  const int number = opt.constellation.value_or(s.constellations.front().number);
  const Constellation* c = s.findConstellation(number);
  if (c == nullptr) {
    std::cerr << opt.scenario << ": no constellation " << number << " (the file has";
    for (const auto& k : s.constellations) std::cerr << " " << k.number;
    std::cerr << ")\n";
    return kInvalidInput;
  }

  const std::filesystem::path dir = opt.out_dir.empty() ? "out/" + s.name : opt.out_dir;
  std::filesystem::create_directories(dir);

  const sim::CollisionWorld world(s, *c, meshes);

  const auto& rp = s.parameters.render;
  sim::Renderer renderer(rp.width, rp.height);
  sim::SceneMeshes scene_meshes(renderer, meshes);
  auto t0 = std::chrono::steady_clock::now();
  const sim::Image overview =
      sim::renderOverview(renderer, scene_meshes, s, *c, sim::defaultOverviewView(s));
  sim::RenderInfo info{renderer.context().versionString(), renderer.context().rendererString(),
                       rp.width, rp.height, renderer.msaaSamples(), msSince(t0), 0.0};
  t0 = std::chrono::steady_clock::now();
  sim::writePng(overview, (dir / "overview.png").string());
  info.encode_ms = msSince(t0);

  const std::vector<sim::OutputFile> outputs{{"overview", "overview.png"},
                                             {"summary", "summary.json"}};
  sim::writeFileAtomically((dir / "summary.json").string(),
                           sim::worldSummaryJson(s, *c, world, info, outputs));
  std::cerr << "asr run: " << s.name << " constellation " << c->number << ": "
            << world.objectCount() << " objects, " << world.staticBodyCount()
            << " static bodies\n";
  std::cout << (dir / "overview.png").string() << "\n" << (dir / "summary.json").string() << "\n";
  return kOk;
}

}  // namespace

void addRunCommand(CLI::App& cli, int& exit_code) {
  auto* cmd = cli.add_subcommand("run", "Run a scenario and write its outputs");
  auto opt = std::make_shared<RunOptions>();
  cmd->add_option("scenario", opt->scenario, "Scenario YAML file")->required();
  cmd->add_option("--constellation,-c", opt->constellation,
                  "Constellation number (default: the first in the file)");
  cmd->add_option("--seed", opt->seed, "Seed of every random draw (default: the file's)");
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
