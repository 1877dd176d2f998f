// Speed of the simulated robot (targets in docs/benchmarks.md): simulating 10 s of driving at the
// scenario's time step (target <= 5 ms wall) and one detection query for 10 object types with
// occlusion tests (target <= 1 ms). The "per_10s_driving" counters are wall seconds per 10
// simulated seconds. Then what one run of a batch costs before its loop starts: its world built
// from scratch or from the scenario's StaticWorld, and the robot built in a prebuilt world.

#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/geometry/angles.h"
#include "core/scenario/scenario_catalogue.h"
#include "sim/io/scenario/scenario_loader.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/navigation/path_follower.h"
#include "sim/robot/ptu_pose_correction.h"
#include "sim/robot/simulated_robot.h"
#include "sim/robot/static_world.h"
#include "sim/search_run.h"

namespace {

using namespace asr;

const Scenario& c1() {
  static const Scenario s = sim::loadScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml");
  return s;
}

const Scenario& c2() {
  static const Scenario s = sim::loadScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/C2.yaml");
  return s;
}

// The follower and the diff-drive model alone (with the Bullet body check every step), on a
// fixed path around table_1 of C1: what "simulating driving" costs without planning.
void BM_FollowPathC1(benchmark::State& state) {
  const Scenario& s = c1();
  sim::MeshLibrary meshes;
  const sim::SimulatedRobot robot(s, s.constellations[0], meshes, 1);
  sim::FollowerOptions o;
  o.time_step_s = s.simulation.time_step_s;
  const sim::PathFollower follower(o);
  const std::vector<Eigen::Vector2d> path{
      {3.0, 1.9}, {1.4, 1.9}, {1.4, 4.0}, {4.6, 4.0}, {4.6, 1.9}};
  double simulated = 0;
  for (auto _ : state) {
    sim::DiffDriveBase base(s.robot, sim::BaseState{3.0, 1.9, M_PI / 2});
    std::vector<Eigen::Vector2d> trace;
    const sim::FollowResult r = follower.follow(
        base, path, 0.0, [&](double x, double y) { return robot.bodyCollides(x, y); }, trace);
    if (r.status != sim::FollowStatus::Reached) state.SkipWithError("the path was not followed");
    simulated += r.duration_s;
  }
  state.counters["sim_s_per_follow"] =
      benchmark::Counter(simulated, benchmark::Counter::kAvgIterations);
  state.counters["per_10s_driving"] =
      benchmark::Counter(simulated / 10, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FollowPathC1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Whole moves (plan, follow, noise, PTU correction) back and forth across C1's room.
void BM_MoveToC1(benchmark::State& state) {
  const Scenario& s = c1();
  sim::MeshLibrary meshes;
  sim::SimulatedRobot robot(s, s.constellations[0], meshes, 1);
  const RobotConfiguration goals[] = {{1.2, 1.0, 0.0, 0, -0.3}, {4.5, 4.2, M_PI, 0, -0.3}};
  int i = 0;
  for (auto _ : state) {
    const MoveResult r = robot.moveTo(goals[i++ % 2]);
    if (r.status != MoveStatus::Reached) state.SkipWithError(r.message.c_str());
  }
  const double simulated = robot.clock().total(sim::Activity::Driving);
  state.counters["per_10s_driving"] =
      benchmark::Counter(simulated / 10, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MoveToC1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Ten box types, one object each, in a 5 x 2 grid on a table 1 m in front of the cameras; with
// `occluded`, a panel stands between the cameras and the table, so every ray test is needed.
Scenario tenTypes(bool occluded) {
  Scenario s;
  s.world.room_size = Eigen::Vector3d(6, 4, 2.5);
  Furniture table;
  table.name = "table";
  table.kind = FurnitureKind::Table;
  table.X_WF = makePlanarPose(3.1, 2.0, 0);
  table.size = Eigen::Vector3d(0.6, 1.2, 0.75);
  s.world.furniture.push_back(table);
  if (occluded) {
    Furniture panel;
    panel.name = "panel";
    panel.X_WF = makePlanarPose(2.5, 2.0, 0);
    panel.size = Eigen::Vector3d(0.02, 1.0, 1.3);
    s.world.furniture.push_back(panel);
  }
  for (int i = 0; i < 10; ++i) {
    ObjectType t;
    t.name = "box_" + std::to_string(i);
    t.size = Eigen::Vector3d(0.05, 0.05, 0.05);
    t.lines_of_sight = {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(-0.7071, 0, 0.7071)};
    s.object_types.push_back(t);
  }
  return s;
}

Constellation tenObjects(const Scenario& s) {
  Constellation c;
  c.robot_start = RobotStart{2.0, 2.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < 10; ++i)
    c.objects.push_back({"box_" + std::to_string(i), "1",
                         makePlanarPose(3.0 + 0.08 * (i / 5), 1.84 + 0.08 * (i % 5), 0.0, 0.75)});
  const sim::PanTilt aim = sim::aimAt(s.robot, 2.0, 2.0, 0.0, Eigen::Vector3d(3.04, 2.0, 0.78));
  c.robot_start.pan = aim.pan;
  c.robot_start.tilt = aim.tilt;
  return c;
}

void detectTen(benchmark::State& state, bool occluded, std::size_t expected) {
  const Scenario s = tenTypes(occluded);
  sim::MeshLibrary meshes;
  sim::SimulatedRobot robot(s, tenObjects(s), meshes, 1);
  std::vector<TypeId> types;
  for (const auto& t : s.object_types) types.push_back(*robot.catalogue().findType(t.name));
  for (auto _ : state) {
    const DetectionResult d = robot.detect(types);
    if (d.detections.size() != expected) state.SkipWithError("unexpected number of detections");
    benchmark::DoNotOptimize(d);
  }
}

void BM_Detect10TypesVisible(benchmark::State& state) { detectTen(state, false, 10); }
void BM_Detect10TypesOccluded(benchmark::State& state) { detectTen(state, true, 0); }
BENCHMARK(BM_Detect10TypesVisible)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Detect10TypesOccluded)->Unit(benchmark::kMicrosecond);

// Building the robot for C1: the Bullet world, the floor map rasterised from it (0.05 m cells),
// its clearance map and the detector's test points.
void BM_ConstructRobotC1(benchmark::State& state) {
  const Scenario& s = c1();
  sim::MeshLibrary meshes;
  for (auto _ : state) {
    sim::SimulatedRobot robot(s, s.constellations[0], meshes, 1);
    benchmark::DoNotOptimize(robot.occupancyGrid());
  }
}
BENCHMARK(BM_ConstructRobotC1)->Unit(benchmark::kMillisecond);

// The world of C2 constellation 3 (10 m x 8 m, 33,000 cells of 5 cm) from scratch: Bullet shapes
// and world, every cell of the floor map tested.
void BM_RunWorldC2FromScratch(benchmark::State& state) {
  const Scenario& s = c2();
  sim::MeshLibrary meshes;
  for (auto _ : state) benchmark::DoNotOptimize(sim::buildRunWorld(s, s.constellations[0], meshes));
}
BENCHMARK(BM_RunWorldC2FromScratch)->Unit(benchmark::kMillisecond);

// What a batch builds once per scenario instead.
void BM_StaticWorldC2(benchmark::State& state) {
  const Scenario& s = c2();
  sim::MeshLibrary meshes;
  for (auto _ : state) benchmark::DoNotOptimize(sim::StaticWorld(s, meshes));
}
BENCHMARK(BM_StaticWorldC2)->Unit(benchmark::kMillisecond);

// The same world from the StaticWorld: shared shapes, only the objects' cells tested again.
void BM_RunWorldC2FromStaticWorld(benchmark::State& state) {
  const Scenario& s = c2();
  sim::MeshLibrary meshes;
  const sim::StaticWorld statics(s, meshes);
  for (auto _ : state)
    benchmark::DoNotOptimize(sim::buildRunWorld(statics, s, s.constellations[0]));
}
BENCHMARK(BM_RunWorldC2FromStaticWorld)->Unit(benchmark::kMicrosecond);

// Its Bullet world alone (the rest is the floor cells near the objects).
void BM_CollisionWorldC2FromShapes(benchmark::State& state) {
  const Scenario& s = c2();
  sim::MeshLibrary meshes;
  const sim::StaticWorld statics(s, meshes);
  double area = 0;
  for (auto _ : state) {
    const sim::CollisionWorld world(statics.shapes(), s.constellations[0]);
    area = 0;
    for (int i = 0; i < world.objectCount(); ++i)
      area += world.objectReach(i).sizes().head<2>().prod();
  }
  state.counters["reach_cells"] = area / 0.0025;
}
BENCHMARK(BM_CollisionWorldC2FromShapes)->Unit(benchmark::kMicrosecond);

// The robot in a prebuilt world of C2 constellation 3, and its parts: the planner (a copy of the
// floor map and its clearance map) and the detector (the objects' test points).
void BM_RobotC2InPrebuiltWorld(benchmark::State& state) {
  const Scenario& s = c2();
  const Constellation& c = s.constellations[0];
  sim::MeshLibrary meshes;
  const auto world = sim::buildRunWorld(s, c, meshes);
  const auto catalogue = std::make_shared<const IdentityCatalogue>(catalogueOf(s, c));
  for (auto _ : state) {
    sim::SimulatedRobot robot(s, c, world, catalogue, meshes, 1);
    benchmark::DoNotOptimize(robot.occupancyGrid());
  }
}
BENCHMARK(BM_RobotC2InPrebuiltWorld)->Unit(benchmark::kMicrosecond);

void BM_PlannerC2(benchmark::State& state) {
  const Scenario& s = c2();
  sim::MeshLibrary meshes;
  const auto world = sim::buildRunWorld(s, s.constellations[0], meshes);
  sim::PlannerOptions o;
  o.robot_radius = s.robot.radius;
  o.clearance = s.simulation.navigation.clearance_m;
  for (auto _ : state) benchmark::DoNotOptimize(sim::AStarPlanner(world->floor, o));
}
BENCHMARK(BM_PlannerC2)->Unit(benchmark::kMicrosecond);

void BM_DetectorC2(benchmark::State& state) {
  const Scenario& s = c2();
  sim::MeshLibrary meshes;
  const auto world = sim::buildRunWorld(s, s.constellations[0], meshes);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        sim::ObjectDetector(s, s.constellations[0], *world->collision, meshes));
}
BENCHMARK(BM_DetectorC2)->Unit(benchmark::kMicrosecond);

void BM_ScenarioCopyC2(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(Scenario(c2()));
}
BENCHMARK(BM_ScenarioCopyC2)->Unit(benchmark::kMicrosecond);

// One variant of a batch, ASR in C2 constellation 3 with the models learnt beforehand: the world
// from scratch or from the StaticWorld, then the robot and the loop (sim::runSearch).
void searchRunC2(benchmark::State& state, bool from_static) {
  const Scenario& s = c2();
  const Constellation& c = s.constellations[0];
  sim::MeshLibrary meshes;
  const ism::SceneModelSet models = sim::learnScenarioSceneModels(s);
  const sim::StaticWorld statics(s, meshes);
  for (auto _ : state) {
    auto world = from_static ? sim::buildRunWorld(statics, s, c) : sim::buildRunWorld(s, c, meshes);
    const RunReport r = sim::runSearch(s, c, models, "asr", 1, std::move(world), meshes);
    state.counters["views"] = static_cast<double>(r.views.size());
  }
}
void BM_SearchRunC2FromScratch(benchmark::State& state) { searchRunC2(state, false); }
void BM_SearchRunC2FromStaticWorld(benchmark::State& state) { searchRunC2(state, true); }
BENCHMARK(BM_SearchRunC2FromScratch)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SearchRunC2FromStaticWorld)->Unit(benchmark::kMillisecond);

}  // namespace
