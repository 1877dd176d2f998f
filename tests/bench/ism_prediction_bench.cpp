// Pose prediction (paper Sec. IV-C): 200 poses per missing object with ShortestPath, and the
// capped exhaustive predictor, for the imported story_1 gedeck tree with one and with two objects
// missing.
// Args: {missing objects}.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/ism/exhaustive_predictor.h"
#include "core/ism/recognizer.h"
#include "core/ism/shortest_path_predictor.h"
#include "sim/io/ism/ism_sqlite.h"

namespace {

using namespace asr;

const std::string kStory1 = ASR_TEST_DATA_DIR "/asr-recordings/story_1/story_1.sqlite";

struct Fixture {
  ism::SceneModelSet models;
  ism::Demonstration demo;
  std::unique_ptr<ism::Recognizer> recognizer;
};

const Fixture& fixture() {
  static const std::unique_ptr<Fixture> f = [] {
    auto f = std::make_unique<Fixture>();
    // the original's own gedeck tree, imported, so that the figure is on the original's model
    f->models = asr::sim::loadIsmModels(kStory1, "gedeck");
    for (auto& d : asr::sim::loadRecordings(kStory1, f->models.type_names, f->models.instance_ids))
      if (d.scene_name == "gedeck") f->demo = std::move(d);
    f->recognizer = std::make_unique<ism::Recognizer>(f->models, ism::RecognitionParams{});
    return f;
  }();
  return *f;
}

ism::SceneInstance instanceWithout(int missing) {
  const Fixture& f = fixture();
  std::vector<ism::Observation> input;
  for (std::size_t i = missing; i < f.demo.tracks.size(); ++i)
    input.push_back(
        {f.demo.tracks[i].type, f.demo.tracks[i].instance, *f.demo.tracks[i].poses[0], 1.0});
  return f.recognizer->recognize(input).front();
}

void BM_ShortestPath200(benchmark::State& state) {
  const int missing = static_cast<int>(state.range(0));
  const ism::SceneInstance instance = instanceWithout(missing);
  const ism::ShortestPathPredictor predictor(fixture().models, 0, {200});
  std::mt19937_64 rng(1);
  std::size_t poses = 0;
  for (auto _ : state) {
    const auto cloud = predictor.predict(instance, rng);
    poses = cloud.size();
    benchmark::DoNotOptimize(cloud.data());
  }
  state.counters["poses"] = static_cast<double>(poses);
  state.counters["per_missing_object_us"] = benchmark::Counter(
      static_cast<double>(missing) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ShortestPath200)->ArgName("missing")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_Exhaustive(benchmark::State& state) {
  const int missing = static_cast<int>(state.range(0));
  const int cap = static_cast<int>(state.range(1));
  const ism::SceneInstance instance = instanceWithout(missing);
  const ism::ExhaustivePredictor predictor(fixture().models, 0, {cap});
  std::mt19937_64 rng(1);
  std::size_t poses = 0;
  for (auto _ : state) {
    const auto cloud = predictor.predict(instance, rng);
    poses = cloud.size();
    benchmark::DoNotOptimize(cloud.data());
  }
  state.counters["poses"] = static_cast<double>(poses);
}
BENCHMARK(BM_Exhaustive)
    ->ArgNames({"missing", "cap"})
    ->ArgsProduct({{1, 2}, {200, 10000}})
    ->Unit(benchmark::kMicrosecond);

void BM_PredictorConstruction(benchmark::State& state) {
  for (auto _ : state) {
    const ism::ShortestPathPredictor predictor(fixture().models, 0, {200});
    benchmark::DoNotOptimize(&predictor);
  }
}
BENCHMARK(BM_PredictorConstruction)->Unit(benchmark::kMicrosecond);

}  // namespace
