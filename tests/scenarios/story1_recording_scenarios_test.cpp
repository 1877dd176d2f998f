// scenarios/story1-rotated-mild.yaml and story1-schrank-2.yaml are what the commands in their
// headers make of the two single-scene story_1 recordings (docs/recordings.md, "The story_1
// recordings"): regenerating them gives the committed files byte for byte, they pass every check
// `asr validate` makes, and ASR recognises the gedeck scene made from the recording in a camera's
// frame (it found one object of eight before the generator turned such recordings upright).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/episode/run_outcome.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/recording/scenario_from_recording.h"
#include "sim/scenario_checks.h"
#include "sim/search_run.h"

namespace asr::sim {
namespace {

const std::string kSource = ASR_SOURCE_DIR;
const std::string kData = "tests/data/asr-recordings/story_1/";

struct Shipped {
  std::string scenario;   // under scenarios/
  std::string recording;  // under kData
};

void PrintTo(const Shipped& p, std::ostream* os) { *os << p.scenario; }

const Shipped kRotatedMild{"story1-rotated-mild.yaml",
                           "gedeck_rotated_normalized_marker_3_hillclimbing_optimized_mild.sqlite"};
const Shipped kSchrank2{"story1-schrank-2.yaml", "gedeck_schrank_2_rotated_normalized_map.sqlite"};

class Story1RecordingScenario : public ::testing::TestWithParam<Shipped> {};

TEST_P(Story1RecordingScenario, IsWhatTheCommandInItsHeaderWrites) {
  const Shipped& p = GetParam();
  std::ifstream in(kSource + "/scenarios/" + p.scenario);
  std::stringstream committed;
  committed << in.rdbuf();
  const std::string command =
      "asr scenario from-recording " + kData + p.recording + " -o scenarios/" + p.scenario;
  ASSERT_NE(committed.str().find("#   " + command + "\n"), std::string::npos);
  FromRecordingOptions o;
  o.recording = kSource + "/" + kData + p.recording;
  o.types_file = defaultObjectTypesFile();
  o.output = kSource + "/scenarios/" + p.scenario;
  o.command = command;
  MeshLibrary meshes;
  EXPECT_EQ(scenarioFromRecording(o, meshes).yaml, committed.str());
}

TEST_P(Story1RecordingScenario, PassesTheChecksWithOneSceneAndConstellation) {
  MeshLibrary meshes;
  const Scenario s = loadCheckedScenario(kSource + "/scenarios/" + GetParam().scenario, meshes);
  EXPECT_EQ(s.scenes.size(), 1u);
  EXPECT_EQ(s.constellations.size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Shipped, Story1RecordingScenario,
                         ::testing::Values(kRotatedMild, kSchrank2), [](const auto& info) {
                           return info.index == 0 ? "RotatedMild" : "Schrank2";
                         });

TEST(Story1RecordingScenarios, RotatedMildStandsUprightOnOneTableAndAsrRecognisesIt) {
  MeshLibrary meshes;
  const Scenario s = loadCheckedScenario(kSource + "/scenarios/" + kRotatedMild.scenario, meshes);
  ASSERT_EQ(s.world.furniture.size(), 1u);  // no rack: nothing is held above the table
  EXPECT_EQ(s.world.furniture[0].kind, FurnitureKind::Table);
  EXPECT_NEAR(s.world.furniture[0].size.z(), 0.698, 1e-6);
  const Constellation& c = s.constellations[0];
  ASSERT_EQ(c.objects.size(), 8u);
  // The lying objects' up (-y) within 30 deg of the vertical (the recording's spread), not
  // 135-148 deg off it as recorded.
  for (const auto& o : c.objects) EXPECT_GT(-o.X_WO.linear()(2, 1), std::cos(M_PI / 6)) << o.type;
  const RunReport r =
      runSearch(s, c, learnScenarioSceneModels(s), "asr", s.parameters.seed, meshes);
  EXPECT_EQ(std::string(outcomeName(r.outcome)), "all_scenes_recognized");
  EXPECT_EQ(r.found.size(), 8u);
}

// The cupboard's marker_1 stands on a board where no view adds three uncovered surface targets:
// found since the direct search takes views that add one (docs/recordings.md).
TEST(Story1RecordingScenarios, AsrRecognisesSchrank2) {
  MeshLibrary meshes;
  const Scenario s = loadCheckedScenario(kSource + "/scenarios/" + kSchrank2.scenario, meshes);
  const RunReport r = runSearch(s, s.constellations[0], learnScenarioSceneModels(s), "asr",
                                s.parameters.seed, meshes);
  EXPECT_EQ(std::string(outcomeName(r.outcome)), "all_scenes_recognized");
  EXPECT_EQ(r.found.size(), 9u);
}

}  // namespace
}  // namespace asr::sim
