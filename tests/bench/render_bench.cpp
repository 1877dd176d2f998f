// Cost of one overview-sized frame on llvmpipe and of encoding it as PNG (docs/rendering.md).

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <unistd.h>

#include "sim/assets/mesh.h"
#include "sim/render/image_io.h"
#include "sim/render/renderer.h"

namespace asr::sim {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

// A w x h grid of quads on the xy plane, two triangles each: a stand-in for a loaded mesh.
TriangleMesh makeGrid(int w, int h, float cell) {
  TriangleMesh mesh;
  for (int y = 0; y <= h; ++y) {
    for (int x = 0; x <= w; ++x) {
      const float z = 0.05f * std::sin(0.7f * x) * std::cos(0.5f * y);
      mesh.positions.emplace_back(x * cell, y * cell, z);
      mesh.normals.push_back(Eigen::Vector3f::UnitZ());
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto i = static_cast<std::uint32_t>(y * (w + 1) + x);
      const auto row = static_cast<std::uint32_t>(w + 1);
      mesh.indices.insert(mesh.indices.end(), {i, i + 1, i + row + 1, i, i + row + 1, i + row});
    }
  }
  return mesh;
}

struct Scene {
  explicit Scene(Renderer& r)
      : box(r.upload(makeBoxMesh(Eigen::Vector3f(0.2f, 0.2f, 0.2f)))),
        floor(r.upload(makeGrid(40, 40, 0.1f))) {}  // 3200 triangles

  Image render(Renderer& r) const {
    const RenderCamera camera = RenderCamera::lookAt({-1.0, -1.5, 2.5}, {2.0, 2.0, 0.0},
                                                     50.0 * std::numbers::pi / 180.0, r.aspect(),
                                                     0.05, 30.0);
    r.beginFrame(camera, {0.95f, 0.95f, 0.95f, 1.0f});
    r.drawMesh(floor, Pose3::Identity(), {0.8f, 0.8f, 0.75f, 1.0f});
    for (int i = 0; i < 50; ++i) {
      const double x = 0.4 + 0.5 * (i % 7);
      const double y = 0.4 + 0.5 * (i / 7);
      r.drawMesh(box, makePlanarPose(x, y, 0.2 * i, 0.1),
                 {0.2f + 0.015f * i, 0.3f, 0.9f - 0.015f * i, 1.0f});
    }
    r.drawLines({{0.0, 0.0, 0.01}, {4.0, 0.0, 0.01}, {0.0, 0.0, 0.01}, {0.0, 4.0, 0.01}},
                {0.1f, 0.1f, 0.1f, 1.0f}, 2.0f);
    r.drawTriangles({{1.0, 1.0, 0.3}, {3.0, 1.5, 1.0}, {3.0, 0.5, 1.0}},
                    {1.0f, 0.2f, 0.2f, 0.3f});
    return r.endFrame();
  }

  MeshId box;
  MeshId floor;
};

void BM_RenderFrame1280x720(benchmark::State& state) {
  Renderer renderer(kWidth, kHeight, static_cast<int>(state.range(0)));
  const Scene scene(renderer);
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.render(renderer));
  }
  state.counters["msaa"] = renderer.msaaSamples();
}
BENCHMARK(BM_RenderFrame1280x720)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WritePng1280x720(benchmark::State& state) {
  Renderer renderer(kWidth, kHeight);
  const Image image = Scene(renderer).render(renderer);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("asr_render_bench_" + std::to_string(::getpid()) + ".png"))
                               .string();
  for (auto _ : state) {
    writePng(image, path);
  }
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePng1280x720)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace asr::sim
