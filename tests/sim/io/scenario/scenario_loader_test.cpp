#include "sim/io/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "core/geometry/angles.h"
#include "core/nbv/predicted_poses.h"
#include "core/scenario/detection_profile.h"

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(ASR_TEST_DATA_DIR) + "/scenarios";

Eigen::Quaterniond quat(const Pose3& X) { return Eigen::Quaterniond(X.rotation()); }

TEST(ScenarioLoader, MinimalFileLoadsWithItsValues) {
  const Scenario s = loadScenario(kScenarios + "/minimal.yaml");
  EXPECT_EQ(s.name, "minimal");  // default: the file's stem
  EXPECT_EQ(s.source_path, fs::absolute(kScenarios + "/minimal.yaml").lexically_normal().string());
  EXPECT_TRUE(s.world.room_size.isApprox(Eigen::Vector3d(8.0, 6.0, 2.6)));

  ASSERT_EQ(s.object_types.size(), 2u);
  const ObjectType& cup = s.object_types[0];
  EXPECT_EQ(cup.mesh_path,
            fs::absolute(kScenarios + "/meshes/triangle.obj").lexically_normal().string());
  EXPECT_TRUE(fs::path(cup.mesh_path).is_absolute());
  EXPECT_FLOAT_EQ(cup.color.g, 0.8f);
  EXPECT_FLOAT_EQ(cup.color.a, 1.0f);
  EXPECT_DOUBLE_EQ(cup.detection_runtime_s, 3.0);  // default
  const ObjectType& plate = s.object_types[1];
  EXPECT_TRUE(plate.mesh_path.empty());
  EXPECT_TRUE(plate.size.isApprox(Eigen::Vector3d(0.2, 0.2, 0.02)));
  ASSERT_EQ(plate.lines_of_sight.size(), 2u);
  EXPECT_DOUBLE_EQ(plate.lines_of_sight[1].norm(), 1.0);
  EXPECT_DOUBLE_EQ(plate.detection_runtime_s, 2.5);

  EXPECT_NEAR(s.robot.max_angular_speed, M_PI / 2, 1e-12);  // 90 deg/s
  EXPECT_NEAR(s.robot.ptu.pan_min, -M_PI / 3, 1e-12);
  EXPECT_NEAR(s.robot.ptu.pan_max, M_PI / 3, 1e-12);
  EXPECT_DOUBLE_EQ(s.robot.ptu.tilt_min, PanTiltUnit{}.tilt_min);  // defaults kept
  EXPECT_DOUBLE_EQ(s.robot.radius, Robot{}.radius);
  EXPECT_DOUBLE_EQ(s.robot.frustum.fovx, FrustumParams{}.fovx);

  ASSERT_EQ(s.constellations.size(), 1u);
  const Constellation& c = s.constellations[0];
  EXPECT_EQ(c.number, 2);
  EXPECT_EQ(c.description, "as demonstrated");
  EXPECT_DOUBLE_EQ(c.robot_start.x, 1.0);
  EXPECT_NEAR(c.robot_start.heading, -M_PI / 2, 1e-12);  // 270 deg wrapped into (-180, 180]
  EXPECT_NEAR(c.robot_start.pan, degToRad(10), 1e-12);
  EXPECT_NEAR(c.robot_start.tilt, degToRad(-30), 1e-12);
  // No `present`: every scene of the scenario, in the file's order.
  EXPECT_EQ(c.present_scenes, (std::vector<std::string>{"breakfast", "listed"}));
  ASSERT_EQ(c.objects.size(), 2u);
  EXPECT_EQ(c.objects[0].id, "1");  // a number turned into a string
  EXPECT_EQ(c.objects[1].id, "0");  // default
  // rpy [90, 0, 0]: a roll about x maps y onto z.
  EXPECT_TRUE((c.objects[0].X_WO.rotation() * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(c.objects[0].X_WO.translation().isApprox(Eigen::Vector3d(2.0, 3.0, 0.8)));
  // orientation [w, x, y, z] = 90 deg about z, within 1e-3 of unit and normalised.
  EXPECT_NEAR(quat(c.objects[1].X_WO)
                  .angularDistance(
                      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-6);

  EXPECT_EQ(s.parameters.seed, Parameters{}.seed);
  EXPECT_EQ(s.parameters.recognition.rater, ism::RaterType::Simple);
  EXPECT_TRUE(s.world.boundary_walls);
  EXPECT_DOUBLE_EQ(s.world.wall_thickness, 0.1);
}

TEST(ScenarioLoader, PresentListsTheScenesAConstellationHolds) {
  const std::string text = R"(world: {room: {size: [4, 4, 3]}}
object_types: [{name: cup, size: [0.1, 0.1, 0.1]}]
robot: {}
scenes:
  - {name: a, objects: [{type: cup, trajectory: [{position: [2, 2, 0.8]}]}]}
  - {name: b, objects: [{type: cup, trajectory: [{position: [2, 2, 0.8]}]}]}
constellations:
  - {number: 1, robot_start: {x: 1, y: 1}, present: [b], objects: []}
  - {number: 2, robot_start: {x: 1, y: 1}, present: [], objects: []}
  - {number: 3, robot_start: {x: 1, y: 1}, objects: []}
)";
  const Scenario s = loadScenarioFromString(text, kScenarios + "/present.yaml");
  EXPECT_EQ(s.constellations[0].present_scenes, std::vector<std::string>{"b"});
  EXPECT_TRUE(s.constellations[1].present_scenes.empty());  // holds none: every scene absent
  EXPECT_EQ(s.constellations[2].present_scenes, (std::vector<std::string>{"a", "b"}));
}

TEST(ScenarioLoader, SlideSquareIsExpandedWithHeightsSplit) {
  const Scenario s = loadScenario(kScenarios + "/minimal.yaml");
  ASSERT_EQ(s.scenes.size(), 2u);
  const SceneDemonstration& breakfast = s.scenes[0];
  EXPECT_EQ(breakfast.name, "breakfast");
  ASSERT_EQ(breakfast.trajectories.size(), 2u);
  const ObjectTrajectory& cup = breakfast.trajectories[0];
  EXPECT_EQ(cup.type, "cup");
  EXPECT_EQ(cup.id, "1");
  ASSERT_EQ(cup.X_WO.size(), 10u);
  for (std::size_t i = 0; i < cup.X_WO.size(); ++i) {
    const Eigen::Vector3d p = cup.X_WO[i].translation();
    EXPECT_LE(std::abs(p.x() - 2.0), 0.05 + 1e-12) << i;
    EXPECT_LE(std::abs(p.y() - 3.0), 0.05 + 1e-12) << i;
    EXPECT_DOUBLE_EQ(p.z(), i < 5 ? 0.8 : 1.2) << i;  // two blocks of five
    EXPECT_NEAR(quat(cup.X_WO[i])
                    .angularDistance(
                        Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))),
                0.0, 1e-12);
  }
  const ObjectTrajectory& plate = breakfast.trajectories[1];
  EXPECT_EQ(plate.id, "0");
  ASSERT_EQ(plate.X_WO.size(), 10u);
  for (const Pose3& X : plate.X_WO) EXPECT_DOUBLE_EQ(X.translation().z(), 0.75);

  const SceneDemonstration& listed = s.scenes[1];
  ASSERT_EQ(listed.trajectories.size(), 1u);
  ASSERT_EQ(listed.trajectories[0].X_WO.size(), 2u);
  // yaw 30 and rpy [0, 0, 30] are the same rotation.
  EXPECT_TRUE(listed.trajectories[0].X_WO[0].rotation().isApprox(
      listed.trajectories[0].X_WO[1].rotation(), 1e-12));
  EXPECT_TRUE(listed.recording_path.empty());
}

TEST(ScenarioLoader, FullExampleLoadsEveryKey) {
  const Scenario s = loadScenario(kScenarios + "/full.yaml");
  EXPECT_EQ(s.name, "kitchen_demo");
  EXPECT_DOUBLE_EQ(s.world.wall_thickness, 0.12);
  ASSERT_EQ(s.world.walls.size(), 2u);
  EXPECT_DOUBLE_EQ(s.world.walls[1].thickness, 0.12);  // default: world.wall_thickness
  EXPECT_DOUBLE_EQ(s.world.walls[1].height, 2.6);      // default: the room's height
  ASSERT_EQ(s.world.furniture.size(), 4u);
  const Furniture& table = s.world.furniture[0];
  EXPECT_EQ(table.kind, FurnitureKind::Table);
  EXPECT_TRUE(table.X_WF.translation().isApprox(Eigen::Vector3d(2.0, 3.0, 0.0)));
  EXPECT_TRUE(
      (table.X_WF.rotation() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  const Furniture& shelf = s.world.furniture[1];
  EXPECT_EQ(shelf.kind, FurnitureKind::Shelf);
  EXPECT_EQ(shelf.shelf_levels, (std::vector<double>{0.4, 0.8, 1.2}));
  EXPECT_EQ(s.world.furniture[2].kind, FurnitureKind::Box);  // default kind
  const Furniture& sideboard = s.world.furniture[3];
  EXPECT_EQ(sideboard.kind, FurnitureKind::Mesh);
  EXPECT_TRUE(fs::path(sideboard.mesh_path).is_absolute());

  ASSERT_EQ(s.scenes.size(), 3u);
  EXPECT_EQ(s.scenes[1].trajectories[0].X_WO.size(), 16u);
  const fs::path recording = fs::absolute(kScenarios + "/recordings/placeholder.sqlite");
  EXPECT_EQ(s.scenes[2].recording_path, recording.lexically_normal().string());
  EXPECT_EQ(s.scenes[2].recording_pattern, "gedeck");
  EXPECT_TRUE(s.scenes[2].trajectories.empty());

  ASSERT_EQ(s.constellations.size(), 2u);
  EXPECT_TRUE(s.constellations[1].objects.empty());
  EXPECT_NE(s.findConstellation(2), nullptr);

  const Parameters& p = s.parameters;
  EXPECT_EQ(p.seed, 7u);
  EXPECT_DOUBLE_EQ(p.recognition.sensitivity, 0.5);
  EXPECT_NEAR(p.recognition.max_angle_deviation, M_PI / 4, 1e-12);
  EXPECT_EQ(p.recognition.rater, ism::RaterType::Apo);
  EXPECT_EQ(p.nbv.sphere_samples, 384);
  EXPECT_NEAR(p.nbv.normal_angle_threshold, M_PI / 4, 1e-12);
  EXPECT_DOUBLE_EQ(p.nbv.omega_base, 135);
  EXPECT_EQ(p.state_machine.max_views, 50);
  EXPECT_DOUBLE_EQ(p.state_machine.time_limit_s, 3600);
  EXPECT_FALSE(p.state_machine.filter_viewports);
  EXPECT_DOUBLE_EQ(p.state_machine.viewport_distance, 0.2);
  EXPECT_NEAR(p.state_machine.viewport_angle, degToRad(20), 1e-12);
  EXPECT_EQ(p.state_machine.remaining_attempts, 2);
  EXPECT_EQ(p.state_machine.instance_selection, InstanceSelection::Resampling);
  EXPECT_EQ(p.state_machine.importance_resampled_size, 10);
  EXPECT_DOUBLE_EQ(p.state_machine.prediction_generation_factor, 1.5);
  EXPECT_NEAR(p.state_machine.prediction_orientation_error, degToRad(4), 1e-12);
  EXPECT_EQ(p.state_machine.widening_steps, 3);
  EXPECT_FALSE(p.state_machine.place_on_support);
  EXPECT_DOUBLE_EQ(p.state_machine.support_distance, 0.25);
  EXPECT_FALSE(p.state_machine.direct_search);
  EXPECT_DOUBLE_EQ(p.state_machine.direct_search_radius, 0.4);
  EXPECT_FALSE(p.state_machine.occlusion_by_found_objects);
  EXPECT_EQ(p.state_machine.nbv_retries, 1);
  EXPECT_EQ(p.state_machine.seen_test, SeenTest::Centre);
  EXPECT_EQ(p.state_machine.update_fallback, UpdateFallback::Nbv);
  EXPECT_EQ(p.nbv.box_rule, nbv::BoxRule::HalvedArea);
  EXPECT_EQ(p.render.width, 640);
  ASSERT_TRUE(p.render.overview_eye.has_value());
  EXPECT_TRUE(p.render.overview_eye->isApprox(Eigen::Vector3d(4, -2, 5)));
  EXPECT_NEAR(p.render.overview_fovy, degToRad(50), 1e-12);
  EXPECT_EQ(p.render.overview_framing, OverviewFraming::Room);
  EXPECT_EQ(p.render.camera_width, 320);
  EXPECT_NEAR(s.robot.frustum.fovy, degToRad(20), 1e-12);
  EXPECT_NEAR(s.robot.max_angular_accel, degToRad(90), 1e-12);
}

// The annotated example in the format's documentation is valid and means the same as full.yaml.
TEST(ScenarioLoader, DocumentationExampleLoads) {
  std::ifstream in(std::string(ASR_SOURCE_DIR) + "/docs/scenario-format.md");
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const auto section = text.find("## Complete example");
  ASSERT_NE(section, std::string::npos);
  const auto begin = text.find("```yaml\n", section);
  ASSERT_NE(begin, std::string::npos);
  const auto end = text.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const Scenario example =
      loadScenarioFromString(text.substr(begin + 8, end - begin - 8), kScenarios + "/doc.yaml");
  const Scenario full = loadScenario(kScenarios + "/full.yaml");
  EXPECT_EQ(example.name, full.name);
  EXPECT_EQ(example.world.furniture.size(), full.world.furniture.size());
  EXPECT_EQ(example.scenes.size(), full.scenes.size());
  EXPECT_EQ(example.scenes[1].trajectories[0].X_WO.size(), 16u);
  EXPECT_EQ(example.constellations.size(), full.constellations.size());
  ASSERT_NE(full.findType("plate"), nullptr);
  ASSERT_TRUE(full.findType("plate")->box.has_value());
  EXPECT_TRUE(example.findType("plate")->box->isApprox(*full.findType("plate")->box));
  EXPECT_EQ(example.parameters.recognition.rater, full.parameters.recognition.rater);
  EXPECT_EQ(example.parameters.render.overview_framing, full.parameters.render.overview_framing);
  EXPECT_EQ(example.parameters.state_machine.instance_selection,
            full.parameters.state_machine.instance_selection);
}

TEST(ScenarioLoader, RelativePathsResolveAgainstThePathForMessages) {
  const std::string text = R"(world: {room: {size: [4, 4, 3]}}
object_types: [{name: cup, mesh: ../meshes/triangle.obj}]
robot: {}
constellations: [{number: 1, robot_start: {x: 1, y: 1}, objects: []}]
)";
  const Scenario s = loadScenarioFromString(text, kScenarios + "/bad/inline.yaml");
  EXPECT_EQ(s.name, "inline");
  EXPECT_EQ(s.object_types[0].mesh_path,
            fs::absolute(kScenarios + "/meshes/triangle.obj").lexically_normal().string());
}

// `simulation.detection.profile` sets every detection setting; the section's other keys override
// it wherever they stand in the mapping.
TEST(ScenarioLoader, TheDetectionProfileSetsTheDefaultsAndExplicitKeysOverrideIt) {
  const std::string head = R"(world: {room: {size: [4, 4, 3]}}
object_types: [{name: cup, size: [0.1, 0.1, 0.1]}]
robot: {}
constellations: [{number: 1, robot_start: {x: 1, y: 1}, objects: []}]
)";
  const Scenario ideal = loadScenarioFromString(head, kScenarios + "/inline.yaml");
  EXPECT_EQ(ideal.simulation.detection.profile, DetectionProfile::Ideal);
  EXPECT_EQ(ideal.simulation.detection.min_inside_fraction, 0.5);

  const Scenario s = loadScenarioFromString(
      head + "simulation: {detection: {false_negative_rate: 0, profile: original}}\n",
      kScenarios + "/inline.yaml");
  const DetectionSimParams& d = s.simulation.detection;
  EXPECT_EQ(d.profile, DetectionProfile::Original);
  EXPECT_EQ(d.false_negative_rate, 0.0);  // the file's
  EXPECT_EQ(d.min_inside_fraction, 1.0);  // the profile's
  EXPECT_EQ(d.frustum_mode, StereoMode::Either);
  EXPECT_EQ(d.position_noise_m, 0.01);
  EXPECT_EQ(d.orientation_noise_rad, 0.02);
  EXPECT_EQ(keysOffProfile(d), std::vector<std::string>{"false_negative_rate"});
}

}  // namespace
// `kind: rack` with a three-number position: the kitchen's dish rack stands on its table.
TEST(ScenarioLoader, RackStandsOnTheTableItsPositionNames) {
  const Scenario s = loadScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/kitchen.yaml");
  const Furniture* rack = nullptr;
  const Furniture* table = nullptr;
  for (const Furniture& f : s.world.furniture) {
    if (f.name == "rack_1") rack = &f;
    if (f.name == "table_2") table = &f;
  }
  ASSERT_NE(rack, nullptr);
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(rack->kind, FurnitureKind::Rack);
  EXPECT_NEAR(rack->X_WF.translation().z(), table->size.z(), 1e-9);
}

// More lines of sight for a type than nbv::kMaxLinesOfSight: refused at the type's key, exit 2
// for every command that reads the file.
TEST(ScenarioLoader, MoreLinesOfSightThanTheBoundAreRefused) {
  std::ifstream in(kScenarios + "/minimal.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  std::string many = "[";
  for (std::size_t i = 0; i <= nbv::kMaxLinesOfSight; ++i)
    many += (i ? ", " : "") + std::string("[0, 0, 1]");
  many += "]";
  const std::string old_lines = "[[0, 0, 1], [0.7071068, 0.7071068, 0]]";
  ASSERT_NE(text.find(old_lines), std::string::npos);
  text.replace(text.find(old_lines), old_lines.size(), many);
  try {
    loadScenarioFromString(text, kScenarios + "/many-lines.yaml");
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_NE(
        e.diagnostics()[0].str().find("many-lines.yaml:11:21: object_types[1].lines_of_sight: 1001 "
                                      "lines of sight (at most 1000)"),
        std::string::npos)
        << e.diagnostics()[0].str();
  }
}

}  // namespace asr::sim
