// ISM recognition on the shipped story_1 models (b = 0.1 m, θ_max = 30°, SimpleRater), against
// the original library's timings (docs/original-system.md, Original timings; libism-golden/*.csv
// `wall_ms`):
// - all four scene trees loaded at once, as ASR runs it (original: 3.4-4.5 s per call);
// - every golden call, one scene tree loaded, timed one by one (the median of five passes over all
//   calls) and divided into the original's wall time of the same call.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "core/geometry/angles.h"
#include "core/ism/recognizer.h"
#include "sim/io/ism/ism_sqlite.h"
#include "tests/bench/golden_calls.h"

namespace {

using namespace asr;

const std::string kRecordings = ASR_TEST_DATA_DIR "/asr-recordings/story_1/story_1.sqlite";
const std::string kGoldenDir = ASR_TEST_DATA_DIR "/libism-golden";
const std::vector<std::string> kGoldenScenes = {"gedeck", "Gedeck_Schrank_2", "Spuelkorb_3"};

ism::RecognitionParams params() {
  ism::RecognitionParams p;
  p.sensitivity = 0.1;
  p.max_angle_deviation = degToRad(30.0);
  return p;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Time of one call: wall time, and the CPU time of this thread, which the other jobs on the shared
// machine do not inflate.
struct CallTime {
  double wall_ms = 0;
  double cpu_ms = 0;
};

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

template <class F>
CallTime timeCall(F&& f) {
  const double cpu0 = threadCpuMs();
  const auto wall0 = std::chrono::steady_clock::now();
  f();
  const auto wall = std::chrono::steady_clock::now() - wall0;
  return {std::chrono::duration<double, std::milli>(wall).count(), threadCpuMs() - cpu0};
}

// Set t of a demonstration without the first object of each type named in `removed`.
std::vector<ism::Observation> inputOf(const ism::Demonstration& demo,
                                      const std::vector<std::string>& type_names, int t,
                                      std::vector<std::string> removed) {
  std::vector<ism::Observation> input;
  for (const ism::Track& track : demo.tracks) {
    if (!track.poses[t]) continue;
    const auto it = std::find(removed.begin(), removed.end(), type_names[track.type]);
    if (it != removed.end()) {
      removed.erase(it);
      continue;
    }
    input.push_back({track.type, track.instance, *track.poses[t], 1.0});
  }
  return input;
}

// All four story_1 trees loaded; the input is every 10th recorded set of each of the four scenes,
// whole, without its first object and without its first two (171 calls per iteration).
void BM_AllFourTreesLoaded(benchmark::State& state) {
  ism::SceneModelSet models = sim::loadIsmModels(kRecordings);
  const std::vector<ism::Demonstration> demos =
      sim::loadRecordings(kRecordings, models.type_names, models.instance_ids);
  std::vector<std::vector<ism::Observation>> inputs;
  for (const ism::Demonstration& demo : demos) {
    for (int t = 0; t < demo.length(); t += 10) {
      const std::vector<ism::Observation> whole = inputOf(demo, models.type_names, t, {});
      for (std::size_t drop = 0; drop <= 2 && drop < whole.size(); ++drop) {
        inputs.emplace_back(whole.begin() + static_cast<long>(drop), whole.end());
      }
    }
  }
  const ism::Recognizer recognizer(models, params());
  std::vector<double> wall_ms;
  std::vector<double> cpu_ms;
  for (auto _ : state) {
    for (const auto& input : inputs) {
      const CallTime t = timeCall([&] { benchmark::DoNotOptimize(recognizer.recognize(input)); });
      wall_ms.push_back(t.wall_ms);
      cpu_ms.push_back(t.cpu_ms);
    }
  }
  std::sort(cpu_ms.begin(), cpu_ms.end());
  state.counters["trees"] = static_cast<double>(models.scenes.size());
  state.counters["calls"] = static_cast<double>(inputs.size());
  state.counters["median_wall_ms_per_call"] = medianOf(wall_ms);
  state.counters["median_cpu_ms_per_call"] = medianOf(cpu_ms);
  state.counters["p90_cpu_ms_per_call"] = cpu_ms.empty() ? 0.0 : cpu_ms[cpu_ms.size() * 9 / 10];
  state.counters["original_ms_per_call_min"] = 3380.0;
}
BENCHMARK(BM_AllFourTreesLoaded)->Unit(benchmark::kMillisecond)->Iterations(1);

// Every call of the three golden files, each with only its scene's tree loaded as the original
// ran it. Speed-up of a call = original wall_ms / our time; medians over the calls the original
// took >= 10 ms for, and over all calls.
void BM_GoldenCallsSpeedUp(benchmark::State& state) {
  struct Scene {
    ism::Recognizer recognizer;
    std::vector<std::vector<ism::Observation>> inputs;
    std::vector<double> wall_ms;
  };
  std::vector<Scene> scenes;
  for (const std::string& name : kGoldenScenes) {
    ism::SceneModelSet models = sim::loadIsmModels(kRecordings, name);
    const std::vector<ism::Demonstration> demos =
        sim::loadRecordings(kRecordings, models.type_names, models.instance_ids);
    const auto demo = std::find_if(demos.begin(), demos.end(), [&](const ism::Demonstration& d) {
      return d.scene_name == name;
    });
    if (demo == demos.end()) {
      state.SkipWithError(("no recording of " + name).c_str());
      return;
    }
    Scene scene{ism::Recognizer(models, params()), {}, {}};
    for (const bench::GoldenRow& call :
         bench::readGoldenRows(kGoldenDir + "/story_1-" + name + ".csv")) {
      scene.inputs.push_back(inputOf(*demo, models.type_names, call.set, call.removed));
      scene.wall_ms.push_back(call.wall_ms);
    }
    scenes.push_back(std::move(scene));
  }
  // Every call is timed kPasses times, in passes over all calls (so a call's repetitions do not
  // run back to back on warm caches); its time is the median of its repetitions, which a
  // preemption of this VM in one of them does not move. The first pass alone is reported too.
  constexpr int kPasses = 5;
  std::vector<double> original_ms;
  for (const Scene& scene : scenes) {
    original_ms.insert(original_ms.end(), scene.wall_ms.begin(), scene.wall_ms.end());
  }
  std::vector<std::vector<CallTime>> ours(original_ms.size());
  for (auto _ : state) {
    for (int pass = 0; pass < kPasses; ++pass) {
      std::size_t call = 0;
      for (const Scene& scene : scenes) {
        for (const auto& input : scene.inputs) {
          ours[call++].push_back(
              timeCall([&] { benchmark::DoNotOptimize(scene.recognizer.recognize(input)); }));
        }
      }
    }
  }
  // speed-ups by wall time (as the original was timed) and by CPU time (what the noisy shared
  // machine leaves of it); the original's wall_ms used 2 voting threads
  std::vector<double> wall_all, cpu_all, wall_slow, cpu_slow, ms_slow, cpu_slow_first;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    std::vector<double> wall, cpu;
    for (const CallTime& t : ours[i]) {
      wall.push_back(t.wall_ms);
      cpu.push_back(t.cpu_ms);
    }
    const double by_wall = original_ms[i] / std::max(medianOf(wall), 1e-6);
    const double by_cpu = original_ms[i] / std::max(medianOf(cpu), 1e-6);
    wall_all.push_back(by_wall);
    cpu_all.push_back(by_cpu);
    if (original_ms[i] >= 10.0) {
      wall_slow.push_back(by_wall);
      cpu_slow.push_back(by_cpu);
      ms_slow.push_back(medianOf(cpu));
      cpu_slow_first.push_back(original_ms[i] / std::max(ours[i].front().cpu_ms, 1e-6));
    }
  }
  state.counters["calls"] = static_cast<double>(ours.size());
  state.counters["passes"] = kPasses;
  state.counters["calls_original_ge_10ms"] = static_cast<double>(wall_slow.size());
  state.counters["ge_10ms_median_speedup_wall"] = medianOf(wall_slow);
  state.counters["ge_10ms_median_speedup_cpu"] = medianOf(cpu_slow);
  state.counters["ge_10ms_median_speedup_cpu_first_pass"] = medianOf(cpu_slow_first);
  state.counters["ge_10ms_median_cpu_ms"] = medianOf(ms_slow);
  state.counters["all_median_speedup_wall"] = medianOf(wall_all);
  state.counters["all_median_speedup_cpu"] = medianOf(cpu_all);
}
BENCHMARK(BM_GoldenCallsSpeedUp)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
