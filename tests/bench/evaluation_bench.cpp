// A batch of C2 variants (constellation 3, family shift, 10 variants) in one process, as
// `asr evaluate` runs it, beside the same runs as separate `asr run --snapshots none` processes of
// the variants' scenario files (docs/benchmarks.md; target: the batch costs at most a fifth).
// Both include everything each way pays per run: the batch loads the scenario and learns its
// models once and places every variant; each process loads, learns and builds its world anew.
// Arg 0: ASR only; arg 1: ASR and US.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "sim/evaluation/batch_executor.h"
#include "sim/io/atomic_file.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/io/scenario/variant_scenario.h"
#include "sim/scenario_checks.h"

namespace {

using namespace asr;
namespace fs = std::filesystem;

const std::string kC2 = std::string(ASR_SOURCE_DIR) + "/scenarios/C2.yaml";
constexpr int kVariants = 10;

sim::BatchSpec batch(bool with_us) {
  sim::BatchSpec b;
  b.family = evaluation::Family::Shift;
  b.magnitudes = {1.0};
  b.runs = kVariants;
  b.seed = 1;
  b.strategies = {"asr"};
  if (with_us) b.strategies.push_back("us");
  return b;
}

// The variants as scenario files, written once.
const std::vector<std::string>& variantFiles() {
  static const std::vector<std::string> files = [] {
    sim::MeshLibrary meshes;
    const Scenario s = sim::loadCheckedScenario(kC2, meshes);
    const ism::SceneModelSet models = sim::learnScenarioSceneModels(s);
    const fs::path dir = fs::temp_directory_path() / "asr-evaluation-bench";
    fs::create_directories(dir);
    const sim::BatchSpec b = batch(false);
    const sim::StaticWorld statics(s, meshes);
    const sim::BatchContext ctx{s, *s.findConstellation(3), models, meshes, statics};
    std::vector<std::string> out;
    for (const auto& v : sim::batchVariants(b)) {
      const auto r = sim::runVariant(ctx, b, v);
      const std::string name = sim::variantName(s, b, v);
      out.push_back((dir / (name + ".yaml")).string());
      sim::writeFileAtomically(
          out.back(), sim::variantScenarioYaml(s, r.constellation_yaml, name, v.seed, dir));
    }
    return out;
  }();
  return files;
}

void BM_EvaluateBatchC2Shift10(benchmark::State& state) {
  const sim::BatchSpec b = batch(state.range(0) == 1);
  int runs = 0;
  for (auto _ : state) {
    sim::MeshLibrary meshes;
    const Scenario s = sim::loadCheckedScenario(kC2, meshes);
    const ism::SceneModelSet models = sim::learnScenarioSceneModels(s);
    const sim::StaticWorld statics(s, meshes);
    const sim::BatchContext ctx{s, *s.findConstellation(3), models, meshes, statics};
    runs = 0;
    sim::runVariants(ctx, b, sim::batchVariants(b), 1, [&](const sim::VariantRuns& r) {
      runs += static_cast<int>(r.records.size());
    });
  }
  state.counters["runs"] = runs;
}
BENCHMARK(BM_EvaluateBatchC2Shift10)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SeparateAsrRunsC2Shift10(benchmark::State& state) {
  const auto& files = variantFiles();
  const fs::path out = fs::temp_directory_path() / "asr-evaluation-bench-out";
  const std::vector<std::string> strategies =
      state.range(0) == 1 ? std::vector<std::string>{"asr", "us"} : std::vector<std::string>{"asr"};
  for (auto _ : state) {
    for (const auto& file : files)
      for (const auto& strategy : strategies) {
        const std::string cmd = std::string(ASR_CLI_PATH) + " run " + file + " --strategy " +
                                strategy + " --snapshots none --out " + out.string() +
                                " >/dev/null 2>&1";
        if (std::system(cmd.c_str()) != 0) state.SkipWithError(("failed: " + cmd).c_str());
      }
  }
  state.counters["runs"] = static_cast<double>(files.size() * strategies.size());
}
BENCHMARK(BM_SeparateAsrRunsC2Shift10)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
