// NBV estimation speed and quality (targets in docs/benchmarks.md): a C2-sized problem, scaling in
// predicted poses and target objects, and hierarchical vs exhaustive reward on random problems.
// Quality figures are benchmark counters (reward_ratio_median, candidate_ratio_median).
#include <algorithm>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/nbv/nbv_estimator.h"
#include "core/nbv/random_problem.h"

namespace {

using namespace asr::nbv;

// One estimation with the ViewIndex built beforehand, as the ASR loop and `asr nbv --repeat`
// estimate: the index depends on the sensor set-up alone and is built once per run.
void BM_NbvC2Like(benchmark::State& state) {
  const NbvProblem pb = randomProblem(c2LikeSpec(), 1);
  const ViewIndex index(pb.params);
  std::size_t rated = 0;
  for (auto _ : state) {
    const NbvResult r = estimateNbv(pb, index);
    rated = r.candidates_rated;
    benchmark::DoNotOptimize(r.best.reward);
  }
  state.counters["candidates_rated"] = static_cast<double>(rated);
}
BENCHMARK(BM_NbvC2Like)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same with the index built inside every estimation (a caller's first call).
void BM_NbvC2LikeCold(benchmark::State& state) {
  const NbvProblem pb = randomProblem(c2LikeSpec(), 1);
  for (auto _ : state) benchmark::DoNotOptimize(estimateNbv(pb).best.reward);
}
BENCHMARK(BM_NbvC2LikeCold)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Building the ViewIndex of the default parameters alone.
void BM_NbvViewIndex(benchmark::State& state) {
  const NbvProblem pb = randomProblem(c2LikeSpec(), 1);
  for (auto _ : state) benchmark::DoNotOptimize(ViewIndex(pb.params).listItems());
}
BENCHMARK(BM_NbvViewIndex)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The same problem with positions rated on 2 threads (same result bit for bit); wall time is
// the figure here, so it is measured in real time.
void BM_NbvC2LikeThreads(benchmark::State& state) {
  NbvProblem pb = randomProblem(c2LikeSpec(), 1);
  pb.params.threads = static_cast<int>(state.range(0));
  const ViewIndex index(pb.params);
  for (auto _ : state) benchmark::DoNotOptimize(estimateNbv(pb, index).best.reward);
  state.counters["threads"] = pb.params.threads;
}
BENCHMARK(BM_NbvC2LikeThreads)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_NbvPoses(benchmark::State& state) {
  RandomProblemSpec spec = c2LikeSpec();
  spec.poses = static_cast<int>(state.range(0));
  const NbvProblem pb = randomProblem(spec, 2);
  for (auto _ : state) benchmark::DoNotOptimize(estimateNbv(pb).best.reward);
  state.counters["poses"] = spec.poses;
}
BENCHMARK(BM_NbvPoses)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_NbvObjects(benchmark::State& state) {
  RandomProblemSpec spec = c2LikeSpec();
  spec.objects = static_cast<int>(state.range(0));
  const NbvProblem pb = randomProblem(spec, 3);
  for (auto _ : state) benchmark::DoNotOptimize(estimateNbv(pb).best.reward);
  state.counters["objects"] = spec.objects;
}
BENCHMARK(BM_NbvObjects)->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

// Median over random problems of (hierarchical reward / exhaustive reward), both under the
// exhaustive run's utility normaliser, and of (hierarchical / exhaustive candidates rated); the
// exhaustive lattice has the final step's radius (min_spacing) over the whole map
// (docs/nbv.md, "What candidates rated counts").
void BM_NbvQuality(benchmark::State& state) {
  const int problems = static_cast<int>(state.range(0));
  std::vector<double> reward_ratio, candidate_ratio;
  for (auto _ : state) {
    reward_ratio.clear();
    candidate_ratio.clear();
    for (int seed = 1; seed <= problems; ++seed) {
      const NbvProblem pb = randomProblem(c2LikeSpec(), 1000 + seed);
      const NbvResult h = estimateNbv(pb);
      if (!h.found) continue;
      const NbvResult e = exhaustiveNbv(pb, h.steps.back().hex_radius);
      const double u_max = e.steps.back().u_max;
      const double opt = rateView(pb, e.best.X_WP, u_max).reward;
      reward_ratio.push_back(rateView(pb, h.best.X_WP, u_max).reward / opt);
      candidate_ratio.push_back(static_cast<double>(h.candidates_rated) /
                                static_cast<double>(e.candidates_rated));
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  state.counters["problems"] = static_cast<double>(reward_ratio.size());
  state.counters["reward_ratio_median"] = median(reward_ratio);
  state.counters["reward_ratio_min"] =
      reward_ratio.empty() ? 0.0 : *std::min_element(reward_ratio.begin(), reward_ratio.end());
  state.counters["candidate_ratio_median"] = median(candidate_ratio);
}
BENCHMARK(BM_NbvQuality)->Arg(50)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
