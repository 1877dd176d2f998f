#include "sim/io/scenario/variant_scenario.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/io/scenario/scenario_loader.h"
#include "sim/io/yaml/diagnostic.h"

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

const char* kScenario = R"(world:
  room: {size: [4, 4, 2.5]}
object_types:
  - {name: cup, size: [0.1, 0.1, 0.1]}
robot: {}
constellations:
  - number: 1
    description: "one cup"
    robot_start: {x: 1, y: 1}
    objects:
      - {type: cup, position: [2, 2, 0.5]}
)";

// The source file of a variant is read again (variantScenarioYaml) through the one way every
// YAML input file is opened and parsed: a file changed since the scenario was loaded is
// rejected as the loader would reject it.
class VariantSource : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("asr-variant-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::create_directories(dir_);
    path_ = (dir_ / "s.yaml").string();
    write(kScenario);
    scenario_ = loadScenario(path_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& text) { std::ofstream(path_, std::ios::trunc) << text; }
  // The message of the error of variantScenarioYaml on the current file ("" if none).
  std::string errorOfVariant() {
    try {
      variantScenarioYaml(scenario_, constellationYaml(scenario_.constellations[0]), "v", 7, dir_);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::string path_;
  Scenario scenario_;
};

TEST_F(VariantSource, TheUnchangedSourceGivesTheVariant) {
  EXPECT_EQ(errorOfVariant(), "");
  const std::string yaml =
      variantScenarioYaml(scenario_, constellationYaml(scenario_.constellations[0]), "v", 7, dir_);
  write(yaml);
  const Scenario back = loadScenario(path_);
  EXPECT_EQ(back.name, "v");
  EXPECT_EQ(back.parameters.seed, 7u);
}

TEST_F(VariantSource, ADuplicateKeyInTheSourceIsAnError) {
  write(std::string(kScenario) + "robot: {radius: 0.3}\n");
  EXPECT_EQ(errorOfVariant(),
            path_ + ":12:1: robot: duplicate key 'robot' (first given on line 5)");
}

TEST_F(VariantSource, ASyntaxErrorInTheSourceNamesFileLineAndKey) {
  write("world:\n  room: {size: [4, 4, 2.5]\n");
  const std::string error = errorOfVariant();
  EXPECT_EQ(error.rfind(path_ + ":3:", 0), 0u) << error;
  EXPECT_NE(error.find("YAML syntax error"), std::string::npos) << error;
}

TEST_F(VariantSource, AMissingSourceIsAnError) {
  fs::remove(path_);
  EXPECT_EQ(errorOfVariant(), path_ + ": cannot open the file");
}

// A variant's present scenes (the presence family's draw) are in its constellation's text and
// come back as the loader reads them; a name no scene has is refused there too.
TEST(VariantConstellation, CarriesItsPresentScenes) {
  const Scenario s = loadScenarioFromString(R"(world: {room: {size: [4, 4, 2.5]}}
object_types: [{name: cup, size: [0.1, 0.1, 0.1]}]
robot: {}
scenes:
  - {name: a, objects: [{type: cup, trajectory: [{position: [2, 2, 0.5]}]}]}
  - {name: b, objects: [{type: cup, trajectory: [{position: [2, 2, 0.5]}]}]}
constellations:
  - {number: 1, description: one cup, robot_start: {x: 1, y: 1},
     objects: [{type: cup, position: [2, 2, 0.5]}]}
)",
                                            "/tmp/s.yaml");
  Constellation c = s.constellations[0];
  ASSERT_EQ(c.present_scenes, (std::vector<std::string>{"a", "b"}));
  c.present_scenes = {"b"};
  EXPECT_EQ(readConstellationYaml(s, constellationYaml(c)).present_scenes,
            std::vector<std::string>{"b"});
  c.present_scenes.clear();
  EXPECT_TRUE(readConstellationYaml(s, constellationYaml(c)).present_scenes.empty());
  c.present_scenes = {"c"};
  EXPECT_THROW(readConstellationYaml(s, constellationYaml(c)), ScenarioError);
}

}  // namespace
}  // namespace asr::sim
