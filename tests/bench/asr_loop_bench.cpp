// One full ASR run without pictures (target: C1 constellation 1 in at most 2 s wall): learning
// the scene models, building the simulated robot and running the loop (sim::runSearch, the wiring
// of `asr run --snapshots none` after reading the scenario). Counters: views, whether every scene
// was recognised, and the loop's own wall time.
#include <benchmark/benchmark.h>

#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/scenario_checks.h"
#include "sim/search_run.h"

namespace {

using namespace asr;

void runScenario(benchmark::State& state, const char* file, int constellation) {
  sim::MeshLibrary meshes;
  const Scenario s = sim::loadCheckedScenario(std::string(ASR_SOURCE_DIR) + file, meshes);
  RunReport report;
  for (auto _ : state) {
    const ism::SceneModelSet models = sim::learnScenarioSceneModels(s);
    report = sim::runSearch(s, *s.findConstellation(constellation), models, "asr",
                            s.parameters.seed, meshes);
    benchmark::DoNotOptimize(report.views.size());
  }
  state.counters["views"] = static_cast<double>(report.views.size());
  state.counters["loop_wall_ms"] = 1000 * report.wall_time_s;
  state.counters["recognized"] = report.outcome == RunOutcome::AllScenesRecognized;
}

void BM_AsrRunC1Constellation1(benchmark::State& state) {
  runScenario(state, "/scenarios/C1.yaml", 1);
}
BENCHMARK(BM_AsrRunC1Constellation1)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_AsrRunC2Constellation3(benchmark::State& state) {
  runScenario(state, "/scenarios/C2.yaml", 3);
}
BENCHMARK(BM_AsrRunC2Constellation3)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
