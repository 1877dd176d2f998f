// The in-repository copy of the original's story_1 recording through `scenarioFromRecording` with
// the shipped types file (assets/asr-objects.yaml): four scenes, every type known, the two
// breakfast settings on one table, the cupboard a shelf with boards at its recorded heights, and
// a start in every constellation from which the detector finds an object.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/robot/kinematics.h"
#include "sim/detection/object_detector.h"
#include "sim/io/scenario/scenario_loader.h"
#include "sim/recording/scenario_from_recording.h"
#include "sim/robot/run_world.h"
#include "sim/scenario_checks.h"

namespace asr::sim {
namespace {

const std::string kStory1 =
    std::string(ASR_TEST_DATA_DIR) + "/asr-recordings/story_1/story_1.sqlite";

TEST(Story1Import, FourScenesOnATableAShelfAndARackSupport) {
  FromRecordingOptions o;
  o.recording = kStory1;
  o.types_file = defaultObjectTypesFile();
  o.output = (std::filesystem::temp_directory_path() / "asr_story1_import.yaml").string();
  o.command = "asr scenario from-recording story_1.sqlite";
  MeshLibrary meshes;
  const FromRecordingResult r = scenarioFromRecording(o, meshes);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  const Scenario s = loadScenarioFromString(r.yaml, o.output);
  EXPECT_TRUE(checkScenarioGeometry(s, meshes).empty());

  ASSERT_EQ(s.scenes.size(), 4u);
  EXPECT_EQ(s.scenes[0].name, "Gedeck_Ende");
  EXPECT_EQ(s.scenes[3].name, "Spuelkorb_3");
  ASSERT_EQ(s.constellations.size(), 4u);
  EXPECT_EQ(s.constellations[0].objects.size(), 8u);
  EXPECT_EQ(s.constellations[2].objects.size(), 9u);
  EXPECT_EQ(s.constellations[3].objects.size(), 10u);

  // Gedeck_Ende and gedeck share the table (their last sets' lowest base: 0.701 m); the cupboard
  // has boards at its four recorded levels (0.58, 0.85, 1.18, 1.49 m).
  int tables = 0;
  const Furniture* shelf = nullptr;
  for (const Furniture& f : s.world.furniture) {
    if (f.kind == FurnitureKind::Table && std::abs(f.size.z() - 0.70) < 0.01) ++tables;
    if (f.kind == FurnitureKind::Shelf) shelf = &f;
  }
  EXPECT_EQ(tables, 1);
  ASSERT_NE(shelf, nullptr);
  ASSERT_EQ(shelf->shelf_levels.size(), 4u);
  const double expected[4] = {0.58, 0.85, 1.18, 1.49};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(shelf->shelf_levels[i], expected[i], 0.01) << i;

  for (const Constellation& c : s.constellations) {
    const auto world = buildRunWorld(s, c, meshes);
    const ObjectDetector detector(s, c, *world->collision, meshes);
    const RobotStart& st = c.robot_start;
    std::vector<std::string> types;
    for (const auto& t : s.object_types) types.push_back(t.name);
    EXPECT_FALSE(
        detector
            .visibleObjects(cameraPoses(s.robot.mount, {st.x, st.y, st.heading, st.pan, st.tilt}),
                            types)
            .empty())
        << c.number;
  }
}

}  // namespace
}  // namespace asr::sim
