// ISM scene recognition on the shipped story_1 gedeck model (one scene tree loaded, b = 0.1 m,
// θ_max = 30°, SimpleRater), the case whose original timings are in docs/original-system.md,
// Original timings: the golden calls with one object removed 1,104 ms median, all 336 golden calls
// 917 ms median per call.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "core/geometry/angles.h"
#include "core/ism/recognizer.h"
#include "sim/io/ism/ism_sqlite.h"
#include "tests/bench/golden_calls.h"

namespace {

using namespace asr;

const std::string kRecordings = ASR_TEST_DATA_DIR "/asr-recordings/story_1/story_1.sqlite";
const std::string kGolden = ASR_TEST_DATA_DIR "/libism-golden/story_1-gedeck.csv";

struct Gedeck {
  ism::SceneModelSet models;
  ism::Demonstration demo;
};

const Gedeck* loadGedeck() {
  static const Gedeck* gedeck = []() -> const Gedeck* {
    auto* g = new Gedeck;
    g->models = sim::loadIsmModels(kRecordings, "gedeck");
    for (auto& d : sim::loadRecordings(kRecordings, g->models.type_names, g->models.instance_ids)) {
      if (d.scene_name == "gedeck") g->demo = d;
    }
    return g;
  }();
  return gedeck;
}

ism::RecognitionParams params() {
  ism::RecognitionParams p;
  p.sensitivity = 0.1;
  p.max_angle_deviation = degToRad(30.0);
  return p;
}

// Set t without the objects whose type names are in `removed`.
std::vector<ism::Observation> inputOf(const Gedeck& g, int t,
                                      const std::vector<std::string>& removed) {
  std::vector<ism::Observation> input;
  for (const ism::Track& track : g.demo.tracks) {
    if (!track.poses[t]) continue;
    if (std::find(removed.begin(), removed.end(), g.models.type_names[track.type]) != removed.end())
      continue;
    input.push_back({track.type, track.instance, *track.poses[t], 1.0});
  }
  return input;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct GoldenCall {
  std::string variant;  // full, minus1 or minus2
  std::vector<ism::Observation> input;
};

// The calls of the golden gedeck file: every set whole (full), without one object (minus1) and
// without two (minus2), the objects the original removed named in its `removed` column.
std::vector<GoldenCall> goldenCalls(const Gedeck& g) {
  std::vector<GoldenCall> calls;
  for (const bench::GoldenRow& row : bench::readGoldenRows(kGolden))
    calls.push_back({row.variant, inputOf(g, row.set, row.removed)});
  return calls;
}

double msOf(const ism::Recognizer& recognizer, const std::vector<ism::Observation>& input) {
  const auto start = std::chrono::steady_clock::now();
  auto results = recognizer.recognize(input);
  benchmark::DoNotOptimize(results);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// The original's headline case (docs/original-system.md, Original timings): the 112 golden calls
// with one object removed (each set without the object the original removed), one call per
// iteration.
void BM_GedeckMinusOne(benchmark::State& state) {
  const Gedeck* g = loadGedeck();
  std::vector<std::vector<ism::Observation>> inputs;
  for (GoldenCall& c : goldenCalls(*g)) {
    if (c.variant == "minus1") inputs.push_back(std::move(c.input));
  }
  const ism::Recognizer recognizer(g->models, params());
  std::vector<double> ms;
  std::size_t i = 0;
  for (auto _ : state) ms.push_back(msOf(recognizer, inputs[i++ % inputs.size()]));
  state.counters["calls"] = static_cast<double>(inputs.size());
  state.counters["median_ms"] = medianOf(ms);
  state.counters["original_median_ms"] = 1104.0;
}
BENCHMARK(BM_GedeckMinusOne)->Unit(benchmark::kMillisecond)->Iterations(112);

// Every gedeck set with the Cup removed, one call per iteration, cycling through the sets.
void BM_GedeckMinusCup(benchmark::State& state) {
  const Gedeck* g = loadGedeck();
  const ism::Recognizer recognizer(g->models, params());
  std::vector<std::vector<ism::Observation>> inputs;
  for (int t = 0; t < g->demo.length(); ++t) inputs.push_back(inputOf(*g, t, {"Cup"}));
  std::vector<double> ms;
  std::size_t i = 0;
  for (auto _ : state) ms.push_back(msOf(recognizer, inputs[i++ % inputs.size()]));
  state.counters["median_ms"] = medianOf(ms);
}
BENCHMARK(BM_GedeckMinusCup)->Unit(benchmark::kMillisecond)->Iterations(112);

// All 336 calls of the golden gedeck file.
void BM_GedeckAllGoldenCalls(benchmark::State& state) {
  const Gedeck* g = loadGedeck();
  const std::vector<GoldenCall> calls = goldenCalls(*g);
  const ism::Recognizer recognizer(g->models, params());
  std::vector<double> ms;
  for (auto _ : state) {
    for (const GoldenCall& c : calls) ms.push_back(msOf(recognizer, c.input));
  }
  state.counters["calls"] = static_cast<double>(calls.size());
  state.counters["median_ms_per_call"] = medianOf(ms);
  state.counters["original_median_ms_per_call"] = 917.1;
}
BENCHMARK(BM_GedeckAllGoldenCalls)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
