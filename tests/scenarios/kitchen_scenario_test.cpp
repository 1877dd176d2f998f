// scenarios/kitchen.yaml is what its header's command makes of the in-repository story_1
// recording (docs/recordings.md): regenerating it gives the committed file byte for byte, and it
// passes every check `asr validate` makes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim/recording/scenario_from_recording.h"
#include "sim/scenario_checks.h"

namespace asr::sim {
namespace {

const std::string kSource = ASR_SOURCE_DIR;

TEST(KitchenScenario, IsWhatTheCommandInItsHeaderWrites) {
  std::ifstream in(kSource + "/scenarios/kitchen.yaml");
  std::stringstream committed;
  committed << in.rdbuf();
  const std::string command =
      "asr scenario from-recording tests/data/asr-recordings/story_1/story_1.sqlite -o "
      "scenarios/kitchen.yaml";
  ASSERT_NE(committed.str().find("#   " + command + "\n"), std::string::npos);
  FromRecordingOptions o;
  o.recording = kSource + "/tests/data/asr-recordings/story_1/story_1.sqlite";
  o.types_file = defaultObjectTypesFile();
  o.output = kSource + "/scenarios/kitchen.yaml";
  o.command = command;
  MeshLibrary meshes;
  EXPECT_EQ(scenarioFromRecording(o, meshes).yaml, committed.str());
}

TEST(KitchenScenario, PassesTheChecksWithFourScenesAndConstellations) {
  MeshLibrary meshes;
  const Scenario s = loadCheckedScenario(kSource + "/scenarios/kitchen.yaml", meshes);
  EXPECT_EQ(s.scenes.size(), 4u);
  EXPECT_EQ(s.constellations.size(), 4u);
  EXPECT_TRUE(s.world.objects_may_overlap);
}

// Each constellation holds its own pattern and every other whose model recognises its objects:
// gedeck and Gedeck_Ende are one arrangement of the same dishes (docs/recordings.md).
TEST(KitchenScenario, EachConstellationHoldsTheScenesItsObjectsShow) {
  MeshLibrary meshes;
  const Scenario s = loadCheckedScenario(kSource + "/scenarios/kitchen.yaml", meshes);
  using Names = std::vector<std::string>;
  EXPECT_EQ(s.constellations[0].present_scenes, (Names{"Gedeck_Ende", "gedeck"}));
  EXPECT_EQ(s.constellations[1].present_scenes, (Names{"Gedeck_Ende", "gedeck"}));
  EXPECT_EQ(s.constellations[2].present_scenes, (Names{"Gedeck_Schrank_2"}));
  EXPECT_EQ(s.constellations[3].present_scenes, (Names{"Spuelkorb_3"}));
}

}  // namespace
}  // namespace asr::sim
