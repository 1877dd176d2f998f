// Variants of the shipped scenarios: they stay valid scenarios, their starts see an object, and the
// same seed gives the same variant and runs.
#include "sim/evaluation/variant_runs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/evaluation/object_moves.h"
#include "core/evaluation/presence_draw.h"
#include "core/scenario/detection_profile.h"
#include "sim/evaluation/batch_executor.h"
#include "sim/evaluation/start_pose.h"
#include "sim/io/atomic_file.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/io/scenario/variant_scenario.h"
#include "sim/navigation/astar_planner.h"
#include "sim/robot/simulated_robot.h"
#include "sim/scenario_checks.h"

namespace asr::sim {
namespace {

struct Loaded {
  MeshLibrary meshes;
  Scenario s;
  ism::SceneModelSet models;
  StaticWorld statics;
  explicit Loaded(const std::string& file)
      : s(loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/" + file, meshes)),
        models(learnScenarioSceneModels(s)),
        statics(s, meshes) {}
};

Loaded& c1() {
  static Loaded l("C1.yaml");
  return l;
}
Loaded& c2() {
  static Loaded l("C2.yaml");
  return l;
}

BatchSpec spec(evaluation::Family family, double magnitude, int runs) {
  BatchSpec b;
  b.family = family;
  b.magnitudes = {magnitude};
  b.runs = runs;
  b.seed = 1;
  b.strategies = {"asr"};
  return b;
}

// Every variant of every family, written as a scenario file, passes the checks `asr validate`
// runs (no object inside furniture or another object, a free start), keeps every object on its
// support surface, and its start's first detection finds the object it was drawn for.
void checkFamily(Loaded& l, int constellation, evaluation::Family family, double magnitude) {
  const Constellation& base = *l.s.findConstellation(constellation);
  const BatchContext ctx{l.s, base, l.models, l.meshes, l.statics, {}, {}};
  const BatchSpec b = spec(family, magnitude, 4);
  const auto surfaces = supportSurfaces(l.s.world);
  // One folder per test: CTest runs the tests of this file in parallel processes.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("asr-variant-test-" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(dir);
  for (const VariantSpec& v : batchVariants(b)) {
    const VariantRuns r = runVariant(ctx, b, v);
    ASSERT_TRUE(r.placed) << r.records.front().note;
    const Constellation c = readConstellationYaml(l.s, r.constellation_yaml);
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
      const auto before = evaluation::standingSurface(surfaces, base.objects[i]);
      const auto after = evaluation::standingSurface(surfaces, c.objects[i]);
      ASSERT_TRUE(after) << c.objects[i].type;
      EXPECT_EQ(before, after) << c.objects[i].type;
    }
    const std::string name = variantName(l.s, b, v);
    const auto file = dir / (name + ".yaml");
    writeFileAtomically(file.string(),
                        variantScenarioYaml(l.s, r.constellation_yaml, name, v.seed, dir));
    MeshLibrary meshes;
    EXPECT_NO_THROW(loadCheckedScenario(file.string(), meshes)) << file;

    SimulatedRobot robot(l.s, c, l.meshes, 1);
    std::vector<TypeId> all;
    for (int t = 0; t < robot.catalogue().typeCount(); ++t) all.push_back(TypeId{t});
    bool seen = false;
    for (const Detection& d : robot.detect(all).detections)
      seen = seen || robot.catalogue().objectName(d.object) == r.records.front().start_object;
    EXPECT_TRUE(seen) << name << " starts in front of " << r.records.front().start_object;
  }
  std::filesystem::remove_all(dir);
}

TEST(VariantRuns, StartVariantsOfC1AreValidAndSeeTheirObject) {
  checkFamily(c1(), 1, evaluation::Family::Start, 0.0);
}
TEST(VariantRuns, ShiftVariantsOfC2AreValidAndSeeTheirObject) {
  checkFamily(c2(), 3, evaluation::Family::Shift, 1.0);
}
TEST(VariantRuns, GroupVariantsOfC2AreValidAndSeeTheirObject) {
  checkFamily(c2(), 3, evaluation::Family::Group, 1.0);
}
TEST(VariantRuns, RotateVariantsOfC1AreValidAndSeeTheirObject) {
  checkFamily(c1(), 1, evaluation::Family::Rotate, 2.0);
}

// The first detection at `start` in variant `c` finds the object named `owner`.
bool detectedFrom(Loaded& l, Constellation c, const RobotStart& start, const std::string& owner) {
  c.robot_start = start;
  SimulatedRobot robot(l.s, c, l.meshes, 1);
  std::vector<TypeId> all;
  for (int t = 0; t < robot.catalogue().typeCount(); ++t) all.push_back(TypeId{t});
  for (const Detection& d : robot.detect(all).detections)
    if (robot.catalogue().objectName(d.object) == owner) return true;
  return false;
}

// Drop variants are valid scenarios (nothing inside anything, a free start that sees its object),
// and the ideal detector (the scenario's) finds every object they dropped from some free pose.
TEST(VariantRuns, DropVariantsOfC2AreValidAndTheIdealDetectorSeesEveryObject) {
  Loaded& l = c2();
  ASSERT_EQ(l.s.simulation.detection.profile, DetectionProfile::Ideal);
  const Constellation& base = *l.s.findConstellation(3);
  const BatchContext ctx{l.s, base, l.models, l.meshes, l.statics, {}, {}};
  const BatchSpec b = spec(evaluation::Family::Drop, 1.0, 3);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "asr-variant-drop";
  std::filesystem::create_directories(dir);
  for (const VariantSpec& v : batchVariants(b)) {
    const VariantRuns r = runVariant(ctx, b, v);
    ASSERT_TRUE(r.placed) << r.records.front().note;
    EXPECT_EQ(r.records.front().note.rfind("dropped: ", 0), 0u) << r.records.front().note;
    const std::string name = variantName(l.s, b, v);
    const auto file = dir / (name + ".yaml");
    writeFileAtomically(file.string(),
                        variantScenarioYaml(l.s, r.constellation_yaml, name, v.seed, dir));
    MeshLibrary meshes;
    EXPECT_NO_THROW(loadCheckedScenario(file.string(), meshes)) << file;

    const Constellation c = readConstellationYaml(l.s, r.constellation_yaml);
    EXPECT_TRUE(detectedFrom(l, c, c.robot_start, r.records.front().start_object));
    const auto world = buildRunWorld(l.statics, l.s, c);
    const StartPoses poses(l.s, c, *world, l.meshes);
    std::mt19937_64 rng(v.seed);
    for (int i = 0; i < static_cast<int>(c.objects.size()); ++i) {
      const auto view = poses.viewOf(i, rng, 2000);
      ASSERT_TRUE(view) << name << ": " << poses.objects()[i].owner;
      EXPECT_TRUE(detectedFrom(l, c, *view, poses.objects()[i].owner))
          << name << ": " << poses.objects()[i].owner;
    }
  }
  std::filesystem::remove_all(dir);
}

// Blind variants keep the objects where they stand; the start is free, the robot can drive to it
// from the constellation's own start, and the same seed gives the same start.
TEST(VariantRuns, BlindStartsAreFreeConnectedAndTheSameForASeed) {
  Loaded& l = c2();
  const Constellation& base = *l.s.findConstellation(3);
  const BatchContext ctx{l.s, base, l.models, l.meshes, l.statics, {}, {}};
  const BatchSpec b = spec(evaluation::Family::Blind, 0.0, 4);
  const auto world = buildRunWorld(l.statics, l.s, base);
  PlannerOptions options;
  options.robot_radius = l.s.robot.radius;
  const AStarPlanner planner(world->floor, options);
  std::set<std::string> starts;
  for (const VariantSpec& v : batchVariants(b)) {
    const VariantRuns r = runVariant(ctx, b, v);
    ASSERT_TRUE(r.placed) << r.records.front().note;
    EXPECT_EQ(r.records.front().start_object, "");
    const Constellation c = readConstellationYaml(l.s, r.constellation_yaml);
    for (std::size_t i = 0; i < c.objects.size(); ++i)
      EXPECT_TRUE(c.objects[i].X_WO.isApprox(base.objects[i].X_WO, 1e-12));
    const RobotStart& start = c.robot_start;
    EXPECT_FALSE(world->collision->cylinderCollides(
        start.x, start.y, l.s.robot.radius + l.s.simulation.navigation.clearance_m,
        l.s.robot.mount.ptu_position_R.z()));
    const Plan plan = planner.plan({base.robot_start.x, base.robot_start.y}, {start.x, start.y});
    EXPECT_EQ(plan.status, PlanStatus::Found) << toString(plan.status);
    EXPECT_GE(start.pan, l.s.robot.ptu.pan_min);
    EXPECT_LE(start.pan, l.s.robot.ptu.pan_max);
    EXPECT_GE(start.tilt, l.s.robot.ptu.tilt_min);
    EXPECT_LE(start.tilt, l.s.robot.ptu.tilt_max);
    starts.insert(r.constellation_yaml);
    EXPECT_EQ(runVariant(ctx, b, v).constellation_yaml, r.constellation_yaml);
  }
  EXPECT_EQ(starts.size(), 4u);  // every variant its own start
}

// The kitchen's scenes all use the same dishes: every variant holds the scenes of one
// constellation (1 and 2: gedeck and Gedeck_Ende, one arrangement), with its objects and start,
// whatever constellation the batch varies; the same seed gives the same variant; the runs' truth
// is the scenes that constellation holds.
TEST(VariantRuns, PresenceVariantsOfTheKitchenHoldTheScenesOfOneConstellation) {
  static Loaded kitchen("kitchen.yaml");
  Loaded& l = kitchen;
  const BatchContext ctx{l.s, *l.s.findConstellation(2), l.models, l.meshes, l.statics, {}, {}};
  BatchSpec b = spec(evaluation::Family::Presence, 0.0, 6);
  b.strategies = {"oracle"};
  std::set<std::string> drawn;
  for (const VariantSpec& v : batchVariants(b)) {
    const VariantRuns r = runVariant(ctx, b, v);
    ASSERT_TRUE(r.placed) << r.records.front().note;
    const Constellation c = readConstellationYaml(l.s, r.constellation_yaml);
    // The scenes of one constellation: constellations 1 and 2 hold gedeck and Gedeck_Ende (one
    // arrangement), 3 and 4 one scene each. The varied constellation gives them if it holds
    // them, else the first that does.
    const std::string scene = c.present_scenes.empty() ? "" : c.present_scenes[0];
    drawn.insert(scene);
    const Constellation* source = nullptr;
    if (ctx.base.present_scenes == c.present_scenes) source = &ctx.base;
    for (const Constellation& k : l.s.constellations)
      if (source == nullptr && k.present_scenes == c.present_scenes) source = &k;
    ASSERT_NE(source, nullptr) << scene;
    ASSERT_EQ(c.objects.size(), source->objects.size()) << scene;
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
      EXPECT_EQ(c.objects[i].type + c.objects[i].id,
                source->objects[i].type + source->objects[i].id);
      EXPECT_TRUE(c.objects[i].X_WO.isApprox(source->objects[i].X_WO, 1e-12));
    }
    EXPECT_NEAR(c.robot_start.x, source->robot_start.x, 1e-12);
    EXPECT_NEAR(c.robot_start.heading, source->robot_start.heading, 1e-12);
    const auto& truth = r.records.front().scene_presence;
    ASSERT_EQ(truth.size(), l.s.scenes.size());
    for (const auto& p : truth)
      EXPECT_EQ(p.present, std::find(c.present_scenes.begin(), c.present_scenes.end(), p.scene) !=
                               c.present_scenes.end())
          << p.scene;
    EXPECT_EQ(runVariant(ctx, b, v).constellation_yaml, r.constellation_yaml);
  }
  EXPECT_GE(drawn.size(), 2u);  // not always the same scene
}

// In C2 (as in C1, which has one scene) a constellation holds both scenes with their own
// objects: the objects of an absent scene go, the others stay where they stand, at least one
// scene is present, and the start is the constellation's own.
TEST(VariantRuns, PresenceVariantsOfC2RemoveTheAbsentScenesObjects) {
  Loaded& l = c2();
  const Constellation& base = *l.s.findConstellation(3);
  ASSERT_EQ(base.present_scenes.size(), l.s.scenes.size());
  const BatchContext ctx{l.s, base, l.models, l.meshes, l.statics, {}, {}};
  BatchSpec b = spec(evaluation::Family::Presence, 0.0, 6);
  b.strategies = {"oracle"};
  const auto scenes = evaluation::sceneObjectsOf(l.models);
  int with_absent = 0;
  for (const VariantSpec& v : batchVariants(b)) {
    const VariantRuns r = runVariant(ctx, b, v);
    ASSERT_TRUE(r.placed) << r.records.front().note;
    const Constellation c = readConstellationYaml(l.s, r.constellation_yaml);
    ASSERT_FALSE(c.present_scenes.empty());
    with_absent += c.present_scenes.size() < scenes.size();
    std::set<std::string> expected;
    for (const auto& scene : scenes) {
      const bool present = std::find(c.present_scenes.begin(), c.present_scenes.end(),
                                     scene.scene) != c.present_scenes.end();
      for (const auto& [type, id] : scene.objects)
        if (present) expected.insert(type + "/" + id);
    }
    std::set<std::string> got;
    for (const PlacedObject& o : c.objects) {
      got.insert(o.type + "/" + o.id);
      bool stands = false;
      for (const PlacedObject& b0 : base.objects)
        stands = stands || (b0.type == o.type && b0.id == o.id && b0.X_WO.isApprox(o.X_WO, 1e-12));
      EXPECT_TRUE(stands) << o.type << "/" << o.id;
    }
    EXPECT_EQ(got, expected);
    EXPECT_NEAR(c.robot_start.x, base.robot_start.x, 1e-12);
  }
  EXPECT_GT(with_absent, 0);
}

TEST(VariantRuns, ADropWithNothingToLandOnIsUnplaceable) {
  Loaded& l = c1();
  Scenario s = l.s;
  s.world.furniture.clear();
  const StaticWorld statics(s, l.meshes);
  const BatchContext ctx{s, *s.findConstellation(1), l.models, l.meshes, statics, {}, {}};
  const BatchSpec b = spec(evaluation::Family::Drop, 1.0, 1);
  const VariantRuns r = runVariant(ctx, b, batchVariants(b)[0]);
  EXPECT_FALSE(r.placed);
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].outcome, evaluation::kUnplaceable);
  EXPECT_NE(r.records[0].note.find("no furniture"), std::string::npos) << r.records[0].note;
}

TEST(VariantRuns, SameSeedSameVariantAndRuns) {
  Loaded& l = c2();
  const BatchContext ctx{l.s, *l.s.findConstellation(3), l.models, l.meshes, l.statics, {}, {}};
  BatchSpec b = spec(evaluation::Family::Shift, 1.0, 2);
  b.strategies = {"asr", "us"};
  const VariantSpec v = batchVariants(b)[1];
  const VariantRuns first = runVariant(ctx, b, v), second = runVariant(ctx, b, v);
  EXPECT_EQ(first.constellation_yaml, second.constellation_yaml);
  ASSERT_EQ(first.records.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(first.records[i].outcome, second.records[i].outcome);
    EXPECT_EQ(first.records[i].views, second.records[i].views);
    EXPECT_EQ(first.records[i].sim_time_s, second.records[i].sim_time_s);
  }
  EXPECT_EQ(first.records[1].strategy, "us");
  // Another seed, another variant.
  EXPECT_NE(runVariant(ctx, b, batchVariants(b)[0]).constellation_yaml, first.constellation_yaml);
}

TEST(VariantRuns, AVariantThatCannotBePlacedIsReported) {
  Loaded& l = c1();
  // A camera that can only look up at the ceiling sees no object from anywhere.
  Scenario s = l.s;
  s.robot.ptu.tilt_min = 0.6;
  s.robot.ptu.tilt_max = 0.7;
  Constellation base = *s.findConstellation(1);
  base.robot_start.tilt = 0.65;
  const StaticWorld statics(s, l.meshes);
  const BatchContext ctx{s, base, l.models, l.meshes, statics, {}, {}};
  const BatchSpec b = spec(evaluation::Family::Start, 0.0, 1);
  const VariantRuns r = runVariant(ctx, b, batchVariants(b)[0]);
  EXPECT_FALSE(r.placed);
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].outcome, evaluation::kUnplaceable);
  EXPECT_NE(r.records[0].note.find("no free start"), std::string::npos) << r.records[0].note;
}

TEST(BatchExecutor, ThreadsGiveTheSameResultsInTheSameOrder) {
  Loaded& l = c1();
  const BatchContext ctx{l.s, *l.s.findConstellation(1), l.models, l.meshes, l.statics, {}, {}};
  BatchSpec b = spec(evaluation::Family::Shift, 1.0, 6);
  b.strategies = {"asr", "us"};
  const auto variants = batchVariants(b);
  auto collect = [&](int jobs) {
    std::vector<std::string> lines;
    runVariants(ctx, b, variants, jobs, [&](const VariantRuns& r) {
      for (const auto& rec : r.records)
        lines.push_back(std::to_string(r.spec.number) + " " + rec.strategy + " " + rec.outcome +
                        " " + std::to_string(rec.views) + " " + std::to_string(rec.sim_time_s));
    });
    return lines;
  };
  const auto one = collect(1);
  EXPECT_EQ(one.size(), 12u);
  EXPECT_EQ(collect(3), one);
}

}  // namespace
}  // namespace asr::sim
