// Cost of one overview-sized frame on llvmpipe and of encoding it as PNG, and of the pictures of
// one NBV step: the C2 overview with 2100 predicted poses, the top view, a camera image, and a
// whole C1 step written as four PNGs; the C2 overview of the ASR loop's own first step; and a
// whole C1 run with every step's pictures written, with the share of its wall time that goes to
// rendering and PNG encoding (targets in docs/benchmarks.md; docs/rendering.md).

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "sim/assets/mesh.h"
#include "sim/figures/recorded_run.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/navigation/occupancy_rasterizer.h"
#include "sim/physics/collision_world.h"
#include "sim/render/camera_view.h"
#include "sim/render/image_io.h"
#include "sim/render/renderer.h"
#include "sim/render/snapshot_captions.h"
#include "sim/render/snapshot_layout.h"
#include "sim/render/snapshot_writer.h"
#include "sim/render/step_overview.h"
#include "sim/robot/run_world.h"
#include "sim/scenario_checks.h"
#include "tests/support/sample_steps.h"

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
    const RenderCamera camera =
        RenderCamera::lookAt({-1.0, -1.5, 2.5}, {2.0, 2.0, 0.0}, 50.0 * std::numbers::pi / 180.0,
                             r.aspect(), 0.05, 30.0);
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
    r.drawTriangles({{1.0, 1.0, 0.3}, {3.0, 1.5, 1.0}, {3.0, 0.5, 1.0}}, {1.0f, 0.2f, 0.2f, 0.3f});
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

// A scenario's constellation with its floor map and the first step of a sample search.
struct StepWorld {
  StepWorld(const std::string& name, int constellation, int poses_per_object)
      : scenario(loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/" + name + ".yaml",
                                     meshes)),
        constellation(*scenario.findConstellation(constellation)) {
    const CollisionWorld world(scenario, this->constellation, meshes);
    map = rasterizeFloor(world, scenario.world.room_size.head<2>(),
                         scenario.simulation.navigation.grid_resolution_m,
                         FloorBand{0.02, scenario.robot.mount.ptu_position_R.z()});
    SampleSearchSpec spec;
    spec.max_steps = 1;
    spec.poses_per_object = poses_per_object;
    steps = sampleSearch(scenario, this->constellation, map, spec, 7);
  }

  MeshLibrary meshes;
  Scenario scenario;
  const Constellation& constellation;
  OccupancyGrid map;
  std::vector<StepRecord> steps;
};

StepWorld& c2() {
  static StepWorld world("C2", 3, 300);  // 7 objects, 2100 predicted poses
  return world;
}

// The step overview as written: picture, framing and caption column, 1280 x 720.
// One step overview of `step` at kWidth x kHeight with its caption column, per iteration.
void renderStepOverviewLoop(benchmark::State& state, const Scenario& scenario,
                            const Constellation& constellation, MeshLibrary& mesh_library,
                            const StepRecord& step) {
  const int column = captionColumnWidth(kWidth);
  Renderer renderer(kWidth, kHeight);
  SceneMeshes meshes(renderer, mesh_library);
  const StepScene scene{scenario, constellation};
  const OverviewView view =
      stepOverviewView(scene, step, defaultOverviewView(scenario), kWidth - column, kHeight);
  for (auto _ : state) {
    const Image picture =
        renderStepOverview(renderer, meshes, scene, step, view, kWidth - column, kHeight);
    benchmark::DoNotOptimize(
        captionColumnCanvas({picture, {}}, column, overviewCaption(step), overviewLegend())
            .raster());
  }
  state.counters["poses"] = static_cast<double>(step.predictions->size());
}

void BM_StepOverviewC2(benchmark::State& state) {
  StepWorld& w = c2();
  renderStepOverviewLoop(state, w.scenario, w.constellation, w.meshes, w.steps.front());
}
BENCHMARK(BM_StepOverviewC2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TopViewC2(benchmark::State& state) {
  StepWorld& w = c2();
  const int column = captionColumnWidth(kWidth);
  Renderer renderer(kWidth, kHeight);
  SceneMeshes meshes(renderer, w.meshes);
  const StepScene scene{w.scenario, w.constellation};
  const StepRecord& step = w.steps.front();
  const TopView top(renderer, w.map, step.nbv_parameters->robot_radius);
  for (auto _ : state) {
    const LabelledImage picture =
        top.render(renderer, meshes, scene, step, kWidth - column, kHeight, std::nullopt,
                   Antialiasing::None, markLabelFontPx(kHeight));
    benchmark::DoNotOptimize(
        captionColumnCanvas(picture, column, topViewCaption(step), topViewLegend(step)).raster());
  }
}
BENCHMARK(BM_TopViewC2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CameraImageC2(benchmark::State& state) {
  StepWorld& w = c2();
  const int width = w.scenario.parameters.render.camera_width;
  const int height = cameraImageHeight(w.scenario.robot.frustum, width);
  Renderer renderer(width, height);
  SceneMeshes meshes(renderer, w.meshes);
  const StepScene scene{w.scenario, w.constellation};
  const StepRecord& step = w.steps.front();
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderCameraView(renderer, meshes, scene, step.cameras_reached.X_WL,
                                              *step.catalogue, step.detected, width, height));
  }
}
BENCHMARK(BM_CameraImageC2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One whole step of C1 as `asr run` writes it: four pictures rendered, captioned, encoded and
// written, plus its contact-sheet row; here the caller waits for the worker after each step.
void BM_WriteStepC1(benchmark::State& state) {
  static StepWorld w("C1", 1, 40);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("asr_render_bench_step_" + std::to_string(::getpid())))
                              .string();
  SnapshotWriter writer(w.scenario, w.constellation, w.meshes, w.map,
                        *w.steps.front().nbv_parameters, dir);
  for (auto _ : state) {
    benchmark::DoNotOptimize(writer.writeStep(w.steps.front()));
    writer.finish();
  }
  const SnapshotTiming& t = writer.timing();
  state.counters["render_ms"] = 1e3 * t.render_s / t.steps;
  state.counters["encode_ms"] = 1e3 * t.encode_s / t.steps;  // on the worker thread
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WriteStepC1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The first NBV step of a real ASR run in C2 (constellation 3, seed 1): the loop's own predicted
// poses and NBV, not the sample search's.
struct RealStepC2 {
  RealStepC2()
      : scenario(loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/C2.yaml", meshes)),
        run(recordRun(scenario, 3, learnScenarioSceneModels(scenario), "asr", 1, meshes)) {}
  MeshLibrary meshes;
  Scenario scenario;
  RecordedRun run;
};

// Target: at most 150 ms median for this frame, caption column included.
void BM_StepOverviewC2RealStep(benchmark::State& state) {
  static RealStepC2 w;
  if (w.run.steps.empty()) {
    state.SkipWithError("the C2 run made no NBV step");
    return;
  }
  renderStepOverviewLoop(state, w.scenario, *w.run.constellation, w.meshes, w.run.steps.front());
}
BENCHMARK(BM_StepOverviewC2RealStep)->Unit(benchmark::kMillisecond)->UseRealTime();

// A whole ASR run in C1 (constellation 1) as `asr run --snapshots all` does it in-process: the
// scenario loaded and its models learnt, the snapshot writer made, every step's pictures drawn
// as the loop reports it and written by the worker, then overview.png and the contact sheet.
// pictures_share: the time the calling thread spends on pictures (set-up, drawing, waiting for
// the worker) over the wall time of all of that; the command's own figure is in
// docs/benchmarks.md (target: at most half). loop_share is the same over the loop's wall
// time alone (the simulated loop itself takes a few tens of ms).
void BM_RunC1WithSnapshots(benchmark::State& state) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("asr_render_bench_run_" + std::to_string(::getpid())))
                              .string();
  double pictures_s = 0, wall_s = 0, loop_s = 0, steps = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    MeshLibrary library;
    const Scenario scenario =
        loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml", library);
    const ism::SceneModelSet models = learnScenarioSceneModels(scenario);
    const Constellation& c = *scenario.findConstellation(1);
    const auto world = buildRunWorld(scenario, c, library);
    SnapshotWriter writer(scenario, c, library, world->floor, searchParameters(scenario, {}).nbv,
                          dir);
    AsrCallbacks callbacks;
    callbacks.on_step = [&writer](const StepRecord& step) { writer.writeStep(step); };
    loop_s = runSearch(scenario, c, models, "asr", 1, world, library, callbacks).wall_time_s;
    writer.writeOverview();
    writer.writeContactSheets();
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    pictures_s = writer.timing().callerSeconds();
    steps = writer.timing().steps;
  }
  state.counters["pictures_share"] = pictures_s / wall_s;
  state.counters["loop_share"] = pictures_s / std::max(loop_s, pictures_s);
  state.counters["pictures_s"] = pictures_s;
  state.counters["wall_s"] = wall_s;
  state.counters["steps"] = steps;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RunC1WithSnapshots)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3);

}  // namespace
}  // namespace asr::sim
