// Bad input given inline: details of messages, collection of many errors in one pass, files
// that cannot be read, and robustness against documents broken at any point.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "sim/io/scenario/scenario_loader.h"

namespace asr::sim {
namespace {

const std::string kScenarios = std::string(ASR_TEST_DATA_DIR) + "/scenarios";

// A valid scenario to which the tests append or in which they replace text.
const std::string kValid = R"(world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
robot: {}
constellations:
  - number: 1
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.8]}
)";

std::vector<Diagnostic> errorsOf(const std::string& text, const std::string& file = "t.yaml") {
  try {
    loadScenarioFromString(text, kScenarios + "/" + file);
  } catch (const ScenarioError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "loaded without error:\n" << text;
  return {};
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ScenarioInlineErrors, ValidBaseLoads) {
  EXPECT_NO_THROW(loadScenarioFromString(kValid, kScenarios + "/t.yaml"));
}

TEST(ScenarioInlineErrors, MissingFileIsOneDiagnosticWithoutPosition) {
  const std::string path = kScenarios + "/no_such_scenario.yaml";
  try {
    loadScenario(path);
    FAIL();
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].line, 0);
    EXPECT_EQ(std::string(e.what()), path + ": cannot open the file");
  }
}

TEST(ScenarioInlineErrors, DirectoryIsNotAScenario) {
  const auto d = [] {
    try {
      loadScenario(kScenarios);
    } catch (const ScenarioError& e) {
      return e.diagnostics();
    }
    return std::vector<Diagnostic>{};
  }();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("directory"), std::string::npos);
}

TEST(ScenarioInlineErrors, EmptyTextAndNullDocument) {
  for (const std::string text : {"", "\n\n", "---\n", "~\n"}) {
    const auto d = errorsOf(text);
    ASSERT_EQ(d.size(), 1u) << text;
    EXPECT_EQ(d[0].line, 1);
    EXPECT_NE(d[0].message.find("empty"), std::string::npos);
  }
}

TEST(ScenarioInlineErrors, TopLevelScalarIsNotAMapping) {
  const auto d = errorsOf("just a sentence\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].message, "expected a mapping, got 'just a sentence'");
}

TEST(ScenarioInlineErrors, MessageFormatIsFileLineColumnKeyPathMessage) {
  const auto d = errorsOf(replaced(kValid, "robot: {}", "robot: {camera: {fovxx: 30}}"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].line, 5);
  EXPECT_EQ(d[0].column, 18);
  EXPECT_EQ(d[0].str(), kScenarios +
                            "/t.yaml:5:18: robot.camera.fovxx: unknown key 'fovxx'; "
                            "did you mean 'fovx'?");
}

TEST(ScenarioInlineErrors, UnknownKeyWithoutCloseMatchListsTheKeys) {
  const auto d = errorsOf(replaced(kValid, "robot: {}", "robot: {wings: 2}"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("expected one of: radius, wheel_base"), std::string::npos);
}

TEST(ScenarioInlineErrors, ManyIndependentErrorsAreCollectedInFileOrder) {
  std::string text = replaced(kValid, "robot: {}", "robot: {radius: -1, wheel_base: x, speed: 3}");
  text = replaced(text, "{x: 1, y: 1}", "{x: 1, y: 1, pan: 90}");
  text = replaced(text, "type: cup, position", "type: mug, position");
  text += "parameters: {seed: -3, nbv: {omega_utility: 0}}\n";
  const auto d = errorsOf(text);
  ASSERT_EQ(d.size(), 7u);
  for (std::size_t i = 1; i < d.size(); ++i) EXPECT_LE(d[i - 1].line, d[i].line);
  EXPECT_EQ(d[0].key_path, "robot.radius");
  EXPECT_EQ(d.back().key_path, "parameters.nbv.omega_utility");
  try {
    loadScenarioFromString(text, "t.yaml");
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 6);  // one line per diagnostic
  }
}

// parameters.nbv is read by the NBV problem file's reader: it takes the same keys (and clearance)
// and its values are checked by the one NbvSettings::validate().
TEST(ScenarioInlineErrors, NbvSectionSharesTheProblemFilesReaderAndCheck) {
  const Scenario s = loadScenarioFromString(
      kValid + "parameters: {nbv: {aggregation: weighted_sum, clearance: 0.2}}\n",
      kScenarios + "/t.yaml");
  EXPECT_EQ(s.parameters.nbv.aggregation, nbv::Aggregation::WeightedSum);
  EXPECT_EQ(s.parameters.nbv.clearance, 0.2);
  const auto d = errorsOf(kValid + "parameters:\n  nbv: {omega_utility: 0, max_iterations: x}\n");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].str(),
            kScenarios + "/t.yaml:12:24: parameters.nbv.omega_utility: must be > 0, got 0");
  EXPECT_EQ(d[1].key_path, "parameters.nbv.max_iterations");  // its form: reported once
  EXPECT_NE(d[1].message.find("integer"), std::string::npos) << d[1].message;
}

TEST(ScenarioInlineErrors, DuplicateKeyNamesTheFirstLine) {
  const auto d = errorsOf(kValid + "parameters: {seed: 1}\nparameters: {seed: 2}\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].line, 12);
  EXPECT_EQ(d[0].key_path, "parameters");
  EXPECT_EQ(d[0].message, "duplicate key 'parameters' (first given on line 11)");
}

TEST(ScenarioInlineErrors, DuplicateKeysInNestedFlowAndBlockMappings) {
  const auto d = errorsOf(replaced(kValid, "{type: cup, position: [2, 2, 0.8]}",
                                   "{type: cup, position: [2, 2, 0.8], type: cup}"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key_path, "constellations[0].objects[0].type");
  EXPECT_EQ(d[0].line, 10);
}

TEST(ScenarioInlineErrors, SameKeyInSiblingMappingsIsFine) {
  EXPECT_NO_THROW(
      loadScenarioFromString(replaced(kValid, "      - {type: cup, position: [2, 2, 0.8]}",
                                      "      - {type: cup, position: [2, 2, 0.8]}\n"
                                      "      - {type: cup, id: 2, position: [3, 2, 0.8]}"),
                             "t.yaml"));
}

TEST(ScenarioInlineErrors, UnterminatedQuoteInTheMiddleIsCaught) {
  // yaml-cpp 0.7 swallows the rest of the file into the string instead of failing.
  const auto d = errorsOf(replaced(kValid, "robot: {}", "name: 'kitchen\nrobot: {}"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].line, 5);
  EXPECT_EQ(d[0].key_path, "name");
  EXPECT_NE(d[0].message.find("unterminated"), std::string::npos);
}

TEST(ScenarioInlineErrors, QuotedStringsWithEscapedQuotesAreTerminated) {
  const auto s = loadScenarioFromString(
      replaced(kValid, "robot: {}", "name: 'it''s \"x\"'\nrobot: {}\n# \"odd quote"), "t.yaml");
  EXPECT_EQ(s.name, "it's \"x\"");
}

TEST(ScenarioInlineErrors, PlanarPositionOnlyForFurniture) {
  const auto d = errorsOf(replaced(kValid, "position: [2, 2, 0.8]", "position: [2, 2]"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].message, "expected a list of 3 numbers, got 2 items");
}

TEST(ScenarioInlineErrors, FurnitureAndWallsOutsideTheRoomOrDegenerate) {
  const auto d =
      errorsOf(replaced(kValid, "  room: {size: [8, 6, 2.6]}\n",
                        "  room: {size: [8, 6, 2.6]}\n"
                        "  walls: [{from: [1, 1], to: [1, 1]}, {from: [1, 1], to: [1, 7]}]\n"
                        "  furniture: [{name: t, position: [-1, 1], size: [1, 1, 1]}]\n"));
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].key_path, "world.walls[0].to");
  EXPECT_NE(d[0].message.find("zero length"), std::string::npos);
  EXPECT_EQ(d[1].key_path, "world.walls[1].to");
  EXPECT_NE(d[1].message.find("outside the room [0, 8] x [0, 6]"), std::string::npos);
  EXPECT_EQ(d[2].key_path, "world.furniture[0].position");
}

TEST(ScenarioInlineErrors, SlideSquareLeavingTheRoomAndTooManyHeights) {
  const auto d = errorsOf(replaced(
      kValid, "constellations:",
      "scenes:\n"
      "  - name: a\n"
      "    objects: [{type: cup, slide_square: {position: [0.02, 1, 1], side: 0.1, samples: 4}}]\n"
      "  - name: b\n"
      "    objects: [{type: cup, slide_square: {position: [1, 1, 1], side: 0.1, samples: 2,\n"
      "                                         heights: [0.5, 0.7, 0.9]}}]\n"
      "constellations:"));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].key_path, "scenes[0].objects[0].slide_square");
  EXPECT_NE(d[0].message.find("sample 0 at (-0.03, 0.95, 1) is outside"), std::string::npos);
  EXPECT_EQ(d[1].key_path, "scenes[1].objects[0].slide_square.heights");
  EXPECT_NE(d[1].message.find("more heights (3) than samples (2)"), std::string::npos);
}

TEST(ScenarioInlineErrors, SceneNeedsObjectsOrRecordingAndObjectsNeedATrajectory) {
  const auto d = errorsOf(replaced(kValid, "constellations:",
                                   "scenes:\n  - {name: a}\n  - {name: b, objects: [{type: cup}]}\n"
                                   "constellations:"));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].key_path, "scenes[0]");
  EXPECT_NE(d[0].message.find("'objects' or 'recording'"), std::string::npos);
  EXPECT_EQ(d[1].key_path, "scenes[1].objects[0]");
  EXPECT_NE(d[1].message.find("'trajectory' or 'slide_square'"), std::string::npos);
}

TEST(ScenarioInlineErrors, HalfBrokenSectionsDoNotCascade) {
  // A section of the wrong shape is one error; its contents are not checked further.
  const auto d = errorsOf("world: 5\nobject_types: {a: 1}\nrobot: []\nconstellations: x\n");
  ASSERT_EQ(d.size(), 4u);
  for (const auto& x : d) EXPECT_EQ(x.message.rfind("expected a ", 0), 0u) << x.str();
}

TEST(ScenarioInlineErrors, EmptyPathForMessagesStillLoads) {
  // No file name: the name is empty and paths resolve against the working directory.
  EXPECT_EQ(loadScenarioFromString(kValid, "").name, "");
}

TEST(ScenarioInlineErrors, ShelfLevelsAreNotJudgedAgainstABadSize) {
  const auto d = errorsOf(replaced(
      kValid, "  room: {size: [8, 6, 2.6]}\n",
      "  room: {size: [8, 6, 2.6]}\n"
      "  furniture: [{name: s, kind: shelf, position: [1, 1], size: [1, 1], levels: [1.5]}]\n"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key_path, "world.furniture[0].size");
}

// A file cut off at any byte either still loads or fails with a ScenarioError; never anything
// else. Exercises every half-written state of every construct in the full example.
TEST(ScenarioInlineErrors, EveryTruncationOfTheFullExampleFailsCleanly) {
  std::ifstream in(kScenarios + "/full.yaml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string full = buffer.str();
  ASSERT_GT(full.size(), 1000u);
  std::size_t failures = 0;
  for (std::size_t n = 0; n < full.size(); n += 3) {
    try {
      loadScenarioFromString(full.substr(0, n), kScenarios + "/full.yaml");
    } catch (const ScenarioError& e) {
      ++failures;
      EXPECT_FALSE(e.diagnostics().empty());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "cut at " << n << ": " << e.what();
    }
  }
  EXPECT_GT(failures, full.size() / 3 / 2);
}

// The floor map's cells are bounded (docs/scenario-format.md, "Resource bounds"): 250 m x 250 m
// at 5 cm is 25 million cells and loads; a metre more does not, and neither does a finer grid.
TEST(ScenarioInlineErrors, FloorMapCellsAreBounded) {
  const std::string at_the_bound = replaced(kValid, "[8, 6, 2.6]", "[250, 250, 2.6]");
  EXPECT_NO_THROW(loadScenarioFromString(at_the_bound, kScenarios + "/t.yaml"));
  for (const std::string& text :
       {replaced(kValid, "[8, 6, 2.6]", "[251, 250, 2.6]"),
        at_the_bound + "simulation: {navigation: {grid_resolution: 0.04}}\n"}) {
    const std::vector<Diagnostic> d = errorsOf(text);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].line, 2);
    EXPECT_EQ(d[0].key_path, "world.room.size");
    EXPECT_NE(d[0].message.find("floor map would have"), std::string::npos) << d[0].message;
  }
}

}  // namespace
}  // namespace asr::sim

namespace asr::sim {
namespace {

// The question names scenes of the scenario; an unknown one, a repeated one or a scalar is an
// error at its key (docs/asr-loop.md, "Questions and answers").
TEST(ScenarioInlineErrors, TheQuestionNamesScenesOfTheScenario) {
  const std::string with_scene = replaced(kValid, "constellations:", R"(scenes:
  - name: breakfast
    objects:
      - type: cup
        id: "1"
        trajectory:
          - {position: [2.0, 2.0, 0.8]}
          - {position: [2.1, 2.0, 0.8]}
constellations:)");
  const std::string asking = with_scene + "parameters:\n  state_machine:\n    find: [";
  const Scenario s = loadScenarioFromString(asking + "breakfast]\n", kScenarios + "/t.yaml");
  EXPECT_EQ(s.parameters.state_machine.find, std::vector<std::string>{"breakfast"});

  auto unknown = errorsOf(asking + "brekfast]\n");
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0].key_path, "parameters.state_machine.find[0]");
  EXPECT_NE(unknown[0].message.find("unknown scene 'brekfast'"), std::string::npos)
      << unknown[0].message;
  EXPECT_GT(unknown[0].line, 0);
  auto twice = errorsOf(asking + "breakfast, breakfast]\n");
  ASSERT_EQ(twice.size(), 1u);
  EXPECT_EQ(twice[0].key_path, "parameters.state_machine.find");
  auto scalar = errorsOf(with_scene + "parameters:\n  state_machine:\n    find: breakfast\n");
  ASSERT_EQ(scalar.size(), 1u);
  EXPECT_EQ(scalar[0].key_path, "parameters.state_machine.find");
}

}  // namespace
}  // namespace asr::sim
