// The `box` key of object types (docs/scenario-format.md, "Object types"): read in metres in the
// object frame, exclusive with `size`, min < max on every axis, errors at their line and key;
// and the types file, whose top level is `object_types:` (sim/io/scenario/object_types_file.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/io/scenario/object_types_file.h"
#include "sim/io/scenario/scenario_loader.h"

namespace asr::sim {
namespace {

const std::string kScenarios = std::string(ASR_TEST_DATA_DIR) + "/scenarios";

// A valid scenario whose type line (line 4) the tests replace.
std::string scenarioWithType(const std::string& type_line) {
  return "world:\n  room: {size: [8, 6, 2.6]}\nobject_types:\n" + type_line +
         "\nrobot: {}\nconstellations:\n  - number: 1\n    robot_start: {x: 1, y: 1}\n"
         "    objects:\n      - {type: cup, position: [2, 2, 0.8]}\n";
}

std::vector<Diagnostic> errorsOf(const std::string& text) {
  try {
    loadScenarioFromString(text, kScenarios + "/t.yaml");
  } catch (const ScenarioError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "loaded without error:\n" << text;
  return {};
}

TEST(ScenarioObjectBox, BoxIsReadWithItsExtentsAsSize) {
  const Scenario s = loadScenarioFromString(
      scenarioWithType("  - {name: cup, box: {min: [-0.04, -0.055, -0.04], max: [0.04, 0.036, "
                       "0.04]}}"),
      kScenarios + "/t.yaml");
  const ObjectType& t = s.object_types.at(0);
  ASSERT_TRUE(t.box.has_value());
  EXPECT_TRUE(t.box->min().isApprox(Eigen::Vector3d(-0.04, -0.055, -0.04)));
  EXPECT_TRUE(t.box->max().isApprox(Eigen::Vector3d(0.04, 0.036, 0.04)));
  EXPECT_TRUE(t.size.isApprox(Eigen::Vector3d(0.08, 0.091, 0.08)));
  EXPECT_TRUE(t.boxO().center().isApprox(Eigen::Vector3d(0, -0.0095, 0)));
}

TEST(ScenarioObjectBox, SizeTypesHaveNoBox) {
  const Scenario s = loadScenarioFromString(
      scenarioWithType("  - {name: cup, size: [0.08, 0.08, 0.1]}"), kScenarios + "/t.yaml");
  EXPECT_FALSE(s.object_types.at(0).box.has_value());
  EXPECT_TRUE(s.object_types.at(0).boxO().min().isApprox(Eigen::Vector3d(-0.04, -0.04, 0)));
}

TEST(ScenarioObjectBox, SizeAndBoxTogetherIsAnError) {
  const auto d = errorsOf(scenarioWithType(
      "  - {name: cup, size: [0.1, 0.1, 0.1], box: {min: [0, 0, 0], max: [1, 1, 1]}}"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].line, 4);
  EXPECT_EQ(d[0].key_path, "object_types[0].box");
  EXPECT_EQ(d[0].message, "give 'size' or 'box', not both");
}

TEST(ScenarioObjectBox, NeitherSizeNorBoxWithoutMeshIsAnError) {
  const auto d = errorsOf(scenarioWithType("  - {name: cup}"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].line, 4);
  EXPECT_EQ(d[0].key_path, "object_types[0].size");
  EXPECT_NE(d[0].message.find("'size' or 'box'"), std::string::npos) << d[0].message;
}

TEST(ScenarioObjectBox, MinMustBeBelowMaxOnEveryAxis) {
  const auto d =
      errorsOf(scenarioWithType("  - {name: cup, box: {min: [0, 0.2, 0], max: [0.1, 0.1, 0.1]}}"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].line, 4);
  EXPECT_EQ(d[0].key_path, "object_types[0].box.max");
  EXPECT_EQ(d[0].message, "max y must be > min y (0.2), got 0.1");
  // equal is not a box either
  const auto flat =
      errorsOf(scenarioWithType("  - {name: cup, box: {min: [0, 0, 0], max: [0.1, 0.1, 0]}}"));
  ASSERT_EQ(flat.size(), 1u);
  EXPECT_EQ(flat[0].message, "max z must be > min z (0), got 0");
}

TEST(ScenarioObjectBox, BadCornersAreReportedAtTheirKeys) {
  const auto d = errorsOf(scenarioWithType(
      "  - {name: cup, box: {min: [0, 0, .nan], max: [1, 1], centre: [0, 0, 0]}}"));
  std::vector<std::string> keys;
  for (const auto& x : d) keys.push_back(x.key_path);
  // in the order of the line: the NaN, the short list, the unknown key
  EXPECT_EQ(keys, (std::vector<std::string>{"object_types[0].box.min[2]", "object_types[0].box.max",
                                            "object_types[0].box.centre"}));
  const auto missing = errorsOf(scenarioWithType("  - {name: cup, box: {min: [0, 0, 0]}}"));
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].message.find("'max'"), std::string::npos) << missing[0].message;
}

class TypesFile : public ::testing::Test {
 protected:
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("asr_types_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string write(const std::string& text) {
    const std::string path = (dir / "types.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(TypesFile, ReadsTheTypesWithTheScenarioReader) {
  const auto types = loadObjectTypesFile(
      write("object_types:\n  - {name: Cup, box: {min: [-1, -1, -1], max: [1, 1, 1]}, "
            "lines_of_sight: [[0, -1, 0]]}\n  - {name: tea, size: [0.1, 0.1, 0.2]}\n"));
  ASSERT_EQ(types.size(), 2u);
  EXPECT_EQ(types[0].name, "Cup");
  EXPECT_TRUE(types[0].box.has_value());
  EXPECT_TRUE(types[0].lines_of_sight.at(0).isApprox(Eigen::Vector3d(0, -1, 0)));
  EXPECT_FALSE(types[1].box.has_value());
}

TEST_F(TypesFile, ErrorsNameTheFileAndLine) {
  const std::string path = write(
      "object_types:\n  - {name: Cup, size: [0.1, 0.1, 0.1]}\n  - {name: Cup, size: [0.1, "
      "-0.1, 0.1]}\n");
  try {
    loadObjectTypesFile(path);
    FAIL();
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u) << e.what();
    for (const auto& d : e.diagnostics()) {
      EXPECT_EQ(d.file, path);
      EXPECT_EQ(d.line, 3);
    }
  }
  for (const std::string bad : {"", "object_types: 3\n", "types: []\n", "object_types: [\n"}) {
    try {
      loadObjectTypesFile(write(bad));
      ADD_FAILURE() << bad;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.diagnostics().at(0).file, (dir / "types.yaml").string()) << bad;
      EXPECT_GE(e.diagnostics().at(0).line, 1) << bad;
    }
  }
  EXPECT_THROW(loadObjectTypesFile((dir / "none.yaml").string()), ScenarioError);
}

// The types file is opened and parsed as every YAML input file (sim/io/yaml/yaml_document.h).
TEST_F(TypesFile, ADuplicateKeyOrASyntaxErrorNamesFileLineAndKey) {
  const auto errorOf = [this](const std::string& text) -> std::string {
    try {
      loadObjectTypesFile(write(text));
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  };
  const std::string path = (dir / "types.yaml").string();
  EXPECT_EQ(errorOf("object_types:\n  - {name: Cup, size: [0.1, 0.1, 0.1], name: Mug}\n"),
            path + ":2:40: object_types[0].name: duplicate key 'name' (first given on line 2)");
  const std::string syntax = errorOf("object_types:\n  - {name: Cup, size: [0.1, 0.1, 0.1]\n");
  EXPECT_EQ(syntax.rfind(path + ":3:", 0), 0u) << syntax;
  EXPECT_NE(syntax.find("YAML syntax error"), std::string::npos) << syntax;
  EXPECT_EQ(errorOf(""), path + ":1:1: the file is empty (expected a mapping with 'object_types')");
  EXPECT_EQ(errorOf("a: 1\n---\nb: 2\n"),
            path + ":1:1: a: unknown key 'a' (expected one of: object_types)\n" + path +
                ":1:1: object_types: missing required key 'object_types'\n" + path +
                ":2:1: a second YAML document ('---'); a types file holds exactly one");
}

}  // namespace
}  // namespace asr::sim
