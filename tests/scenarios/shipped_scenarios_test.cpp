// The shipped scenarios C1 and C2 (paper Sec. VII) load, pass every check and are set up as the
// paper describes: the robot starts seeing the objects it starts with, constellation 2 keeps
// constellation 1's relative poses, constellations 4 and 5 shift and turn constellation 3.
#include <gtest/gtest.h>

#include "core/geometry/quaternion.h"
#include "core/geometry/stereo_frustum.h"
#include "core/robot/kinematics.h"
#include "sim/scenario_checks.h"

namespace asr {
namespace {

Scenario load(const std::string& name) {
  sim::MeshLibrary meshes;
  return sim::loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/" + name, meshes);
}

const PlacedObject& find(const Constellation& c, const std::string& type) {
  for (const auto& o : c.objects)
    if (o.type == type) return o;
  throw std::runtime_error("no " + type);
}

// The object's centre (its origin lifted by half its height) is in both start frustums.
bool seenAtStart(const Scenario& s, const Constellation& c, const std::string& type) {
  const CameraPoses cams = cameraPoses(s.robot.mount, configurationOf(c.robot_start));
  const StereoFrustum stereo(cams.X_WP, s.robot.mount.stereo_baseline, s.robot.frustum);
  const PlacedObject& o = find(c, type);
  const Eigen::Vector3d centre = o.X_WO * Eigen::Vector3d(0, 0, s.findType(type)->size.z() / 2);
  return stereo.contains(centre, StereoMode::Both);
}

TEST(ShippedScenarios, C1HasSceneS1WithFourBoxesAndTwoConstellations) {
  const Scenario s = load("C1.yaml");
  EXPECT_EQ(s.name, "C1");
  ASSERT_EQ(s.scenes.size(), 1u);
  EXPECT_EQ(s.scenes[0].trajectories.size(), 4u);
  ASSERT_NE(s.findConstellation(1), nullptr);
  ASSERT_NE(s.findConstellation(2), nullptr);
  EXPECT_NEAR(s.parameters.recognition.sensitivity, 0.5, 1e-12);
  EXPECT_NEAR(s.parameters.recognition.max_angle_deviation, M_PI / 4, 1e-12);
}

TEST(ShippedScenarios, C1RobotStartsInFrontOfThePurpleBoxOnly) {
  const Scenario s = load("C1.yaml");
  for (int n : {1, 2}) {
    const Constellation& c = *s.findConstellation(n);
    EXPECT_TRUE(seenAtStart(s, c, "box_purple")) << "constellation " << n;
    for (const char* other : {"box_big_red", "box_small_red", "box_yellow"})
      EXPECT_FALSE(seenAtStart(s, c, other)) << other << " in constellation " << n;
  }
}

TEST(ShippedScenarios, C1Constellation2KeepsTheRelativePoses) {
  const Scenario s = load("C1.yaml");
  const Constellation& c1 = *s.findConstellation(1);
  const Constellation& c2 = *s.findConstellation(2);
  const Pose3 X_1P = find(c1, "box_purple").X_WO, X_2P = find(c2, "box_purple").X_WO;
  for (const auto& o : c1.objects) {
    const Pose3 rel1 = relativePose(X_1P, o.X_WO);
    const Pose3 rel2 = relativePose(X_2P, find(c2, o.type).X_WO);
    EXPECT_LT((rel1.translation() - rel2.translation()).norm(), 1e-9) << o.type;
    EXPECT_LT(angleBetween(orientationOf(rel1), orientationOf(rel2)), 1e-6) << o.type;
  }
  // ... but the objects are elsewhere.
  EXPECT_GT((X_1P.translation() - X_2P.translation()).norm(), 1.0);
}

TEST(ShippedScenarios, C2HasScenesS2AndS3SharingTheBoxPair) {
  const Scenario s = load("C2.yaml");
  ASSERT_EQ(s.scenes.size(), 2u);
  EXPECT_EQ(s.scenes[0].name, "S2");
  EXPECT_EQ(s.scenes[0].trajectories.size(), 3u);
  EXPECT_EQ(s.scenes[1].name, "S3");
  EXPECT_EQ(s.scenes[1].trajectories.size(), 6u);
  // The tea box was demonstrated on both shelf levels.
  const auto& tea = s.scenes[0].trajectories[2];
  ASSERT_EQ(tea.type, "tea_box");
  EXPECT_NEAR(tea.X_WO.front().translation().z(), 0.75, 1e-9);
  EXPECT_NEAR(tea.X_WO.back().translation().z(), 1.25, 1e-9);
  EXPECT_NEAR(s.parameters.recognition.sensitivity, 1.0, 1e-12);
  EXPECT_NEAR(s.parameters.recognition.max_angle_deviation, M_PI / 3, 1e-12);
}

TEST(ShippedScenarios, C2RobotStartsInFrontOfItsStartingPair) {
  const Scenario s = load("C2.yaml");
  for (int n : {3, 4}) {
    EXPECT_TRUE(seenAtStart(s, *s.findConstellation(n), "cup")) << n;
    EXPECT_TRUE(seenAtStart(s, *s.findConstellation(n), "plate")) << n;
    EXPECT_FALSE(seenAtStart(s, *s.findConstellation(n), "cereal_box")) << n;
  }
  EXPECT_TRUE(seenAtStart(s, *s.findConstellation(5), "cereal_box"));
  EXPECT_TRUE(seenAtStart(s, *s.findConstellation(5), "milk_carton"));
}

TEST(ShippedScenarios, C2Constellations4And5ShiftAndTurnConstellation3) {
  const Scenario s = load("C2.yaml");
  const Constellation& c3 = *s.findConstellation(3);
  const Constellation& c4 = *s.findConstellation(4);
  const Constellation& c5 = *s.findConstellation(5);
  for (const char* shifted : {"cup", "plate", "salt_shaker", "pepper_mill", "tea_box"})
    EXPECT_NEAR(
        (find(c4, shifted).X_WO.translation() - find(c3, shifted).X_WO.translation()).norm(), 0.30,
        1e-9)
        << shifted;
  for (const char* kept : {"cereal_box", "milk_carton"})
    EXPECT_NEAR((find(c4, kept).X_WO.translation() - find(c3, kept).X_WO.translation()).norm(), 0.0,
                1e-9);
  for (const char* turned : {"cereal_box", "milk_carton"})
    EXPECT_NEAR(
        angleBetween(orientationOf(find(c5, turned).X_WO), orientationOf(find(c3, turned).X_WO)),
        10.0 * M_PI / 180, 1e-9)
        << turned;
}

}  // namespace
}  // namespace asr
