// Recognition time of learnt ISM trees against the number of objects in a generated scene
// (5 to 40) and against the demonstration length (100 to 2,000 time steps), for complete input
// and with one object missing (the case that costs, docs/original-system.md, Original timings).
// Args: {objects, time steps, missing objects (0 or 1)}.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <tuple>

#include "core/ism/recognizer.h"
#include "core/ism/tree_builder.h"

namespace {

using namespace asr;

// Objects on a grid of 0.3 m on a table, each sliding on its own small circle (2 cm, own phase
// and speed): the direction between neighbours never turns by 45 degrees, so the tree builder
// pairs neighbours into a binary tree.
ism::Demonstration generatedScene(int objects, int steps) {
  ism::Demonstration demo;
  demo.scene_name = "generated";
  for (int i = 0; i < objects; ++i) {
    ism::Track track{i, 0, {}};
    const double x = 0.3 * (i % 6), y = 0.3 * (i / 6), yaw = 0.4 * i;
    for (int t = 0; t < steps; ++t) {
      const double phi = 2 * M_PI * t * (1.0 + 0.1 * i) / 50.0 + i;
      track.poses.push_back(makePlanarPose(x + 0.02 * std::cos(phi), y + 0.02 * std::sin(phi),
                                           yaw + 0.05 * std::sin(phi), 0.75));
    }
    demo.tracks.push_back(std::move(track));
  }
  return demo;
}

struct Fixture {
  ism::Demonstration demo;
  ism::SceneModelSet models;
  std::unique_ptr<ism::Recognizer> recognizer;
};

const Fixture& fixture(int objects, int steps) {
  static std::map<std::pair<int, int>, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[{objects, steps}];
  if (!slot) {
    slot = std::make_unique<Fixture>();
    slot->demo = generatedScene(objects, steps);
    for (int i = 0; i < objects; ++i)
      slot->models.type_names.push_back("object_" + std::to_string(i));
    slot->models.instance_ids = {"0"};
    ism::addSceneModel(slot->models, ism::learnSceneModel(slot->demo));
    slot->recognizer = std::make_unique<ism::Recognizer>(slot->models, ism::RecognitionParams{});
  }
  return *slot;
}

void BM_Recognition(benchmark::State& state) {
  const int objects = static_cast<int>(state.range(0));
  const int steps = static_cast<int>(state.range(1));
  const int missing = static_cast<int>(state.range(2));
  const Fixture& f = fixture(objects, steps);
  const int t = steps / 2;
  std::vector<ism::Observation> input;
  for (int i = missing; i < objects; ++i) input.push_back({i, 0, *f.demo.tracks[i].poses[t], 1.0});
  double confidence = 0.0;
  for (auto _ : state) {
    const auto results = f.recognizer->recognize(input);
    confidence = results.empty() ? 0.0 : results.front().confidence;
    benchmark::DoNotOptimize(confidence);
  }
  std::size_t votes = 0;
  for (const ism::Ism& ism : f.models.scenes[0].isms) votes += ism.votes.size();
  state.counters["confidence"] = confidence;
  state.counters["isms"] = static_cast<double>(f.models.scenes[0].isms.size());
  state.counters["votes"] = static_cast<double>(votes);
  state.counters["height"] = f.models.scenes[0].max_height;
}

// Against the number of objects (100 time steps).
BENCHMARK(BM_Recognition)
    ->ArgNames({"objects", "steps", "missing"})
    ->ArgsProduct({benchmark::CreateDenseRange(5, 40, 5), {100}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// Against the demonstration length (8 objects).
BENCHMARK(BM_Recognition)
    ->ArgNames({"objects", "steps", "missing"})
    ->ArgsProduct({{8}, {100, 250, 500, 1000, 2000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
