// Throughput of the frustum tests the NBV search runs millions of times (paper Sec. IV), and of
// the quaternion angle used by the orientation utility.

#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/geometry/camera_convention.h"
#include "core/geometry/frustum.h"
#include "core/geometry/quaternion.h"
#include "core/geometry/stereo_frustum.h"

namespace {

constexpr int kCloudSize = 10000;

// A fixed cloud around a camera at (0, 0, 1.3) looking along +x, within the far plane's reach,
// so that a good share of the points is inside.
const std::vector<Eigen::Vector3d>& cloud() {
  static const std::vector<Eigen::Vector3d> points = [] {
    std::mt19937 rng(2016);
    std::uniform_real_distribution<double> x(-0.5, 2.0), y(-1.0, 1.0), z(0.3, 2.3);
    std::vector<Eigen::Vector3d> out;
    out.reserve(kCloudSize);
    for (int i = 0; i < kCloudSize; ++i) out.emplace_back(x(rng), y(rng), z(rng));
    return out;
  }();
  return points;
}

const asr::Pose3 kCamera = asr::lookAt(Eigen::Vector3d(0, 0, 1.3), Eigen::Vector3d(1, 0.2, 1.1));

void BM_FrustumContains(benchmark::State& state) {
  const asr::Frustum frustum(kCamera, asr::FrustumParams{});
  const auto& points = cloud();
  for (auto _ : state) {
    int inside = 0;
    for (const auto& p : points) inside += frustum.contains(p);
    benchmark::DoNotOptimize(inside);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_FrustumContains);

void BM_StereoFrustumContains(benchmark::State& state) {
  const auto mode = static_cast<asr::StereoMode>(state.range(0));
  const asr::StereoFrustum frustum(kCamera, 0.153, asr::FrustumParams{});
  const auto& points = cloud();
  for (auto _ : state) {
    int inside = 0;
    for (const auto& p : points) inside += frustum.contains(p, mode);
    benchmark::DoNotOptimize(inside);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
  state.SetLabel(asr::toString(mode));
}
BENCHMARK(BM_StereoFrustumContains)
    ->Arg(static_cast<int>(asr::StereoMode::Both))
    ->Arg(static_cast<int>(asr::StereoMode::Either));

void BM_QuaternionAngleBetween(benchmark::State& state) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Quaterniond> qs;
  for (int i = 0; i < 1024; ++i) {
    qs.push_back(asr::normalizedOrThrow(Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng))));
  }
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < qs.size(); ++i) sum += asr::angleBetween(qs[i], qs[i + 1]);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(qs.size() - 1));
}
BENCHMARK(BM_QuaternionAngleBetween);

}  // namespace
