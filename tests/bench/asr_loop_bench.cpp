// One full ASR run without pictures (issue 6: C1 constellation 1 in at most 2 s wall): learning
// the scene models, building the simulated robot and running the loop, as `asr run --snapshots
// none` does after reading the scenario. Counters: views and the loop's own wall time.
#include <benchmark/benchmark.h>

#include "core/asr/asr_loop.h"
#include "sim/io/scenario_scene_models.h"
#include "sim/robot/simulated_robot.h"
#include "sim/scenario_checks.h"

namespace {

using namespace asr;

void runScenario(benchmark::State& state, const char* file, int constellation) {
  sim::MeshLibrary meshes;
  const Scenario s = sim::loadCheckedScenario(std::string(ASR_SOURCE_DIR) + file, meshes);
  const AsrParameters params = asrParametersFrom(s);
  RunReport report;
  for (auto _ : state) {
    const ism::SceneModelSet models = sim::learnScenarioSceneModels(s);
    sim::SimulatedRobot robot(s, *s.findConstellation(constellation), meshes, 1);
    report = runAsr(robot, s, models, params, s.parameters.seed);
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
