// `asr scenario from-recording`: writes a scenario that `asr validate` accepts, warns on stderr
// about types the types file lacks, and on bad input exits 2 naming the file and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

const std::string kStory1 =
    std::string(ASR_TEST_DATA_DIR) + "/asr-recordings/story_1/story_1.sqlite";

TEST(ScenarioCommand, Story1GivesAValidScenarioWithTheRecordingsScenes) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/k.yaml";
  const auto r =
      runCli("scenario from-recording " + kStory1 + " --scenes gedeck,Spuelkorb_3 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // every story_1 type is in assets/asr-objects.yaml
  const std::string text = readTextFile(out);
  EXPECT_EQ(text.rfind("# Generated from a recording", 0), 0u) << text.substr(0, 200);
  EXPECT_NE(text.find("--scenes gedeck,Spuelkorb_3 -o " + out), std::string::npos);
  EXPECT_NE(text.find("pattern: \"gedeck\""), std::string::npos);
  EXPECT_EQ(text.find("Gedeck_Ende"), std::string::npos);
  const auto v = runCli("validate " + out);
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find("2 scenes, 2 constellations"), std::string::npos) << v.out;
}

TEST(ScenarioCommand, ATypeMissingFromTheTypesFileIsAWarning) {
  const std::string dir = makeTempDir();
  std::ofstream(dir + "/types.yaml") << "object_types:\n  - {name: Cup, box: {min: [-0.04, "
                                        "-0.055, -0.04], max: [0.04, 0.036, 0.04]}}\n";
  const auto r = runCli("scenario from-recording " + kStory1 + " --scenes gedeck --types " + dir +
                        "/types.yaml -o " + dir + "/k.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: types file '" + dir + "/types.yaml' has no type 'PlateDeep'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(runCli("validate " + dir + "/k.yaml").exit_code, 0);
}

TEST(ScenarioCommand, BadInputExitsTwoNamingTheFileAndWritesNothing) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/k.yaml";
  std::ofstream(dir + "/text.sqlite") << "not a database\n";
  std::ofstream(dir + "/bad_types.yaml") << "object_types:\n  - {name: Cup}\n";
  std::ofstream(dir + "/dup_types.yaml")
      << "object_types:\n  - {name: Cup, size: [0.1, 0.1, 0.1], name: Mug}\n";
  std::ofstream(dir + "/cut_types.yaml")
      << "object_types:\n  - {name: Cup, size: [0.1, 0.1, 0.1]\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {dir + "/text.sqlite", dir + "/text.sqlite"},
      {dir + "/missing.sqlite", dir + "/missing.sqlite"},
      {kStory1 + " --scenes gedeck,nope", "no pattern 'nope'"},
      {kStory1 + " --set 100000", "--set 100000"},
      {kStory1 + " --types " + dir + "/bad_types.yaml", dir + "/bad_types.yaml:2:"},
      {kStory1 + " --types " + dir + "/dup_types.yaml",
       dir + "/dup_types.yaml:2:40: object_types[0].name: duplicate key 'name'"},
      {kStory1 + " --types " + dir + "/cut_types.yaml", dir + "/cut_types.yaml:3:"}};
  for (const auto& [args, expected] : cases) {
    const auto r = runCli("scenario from-recording " + args + " -o " + out);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
  // an existing file is left as it was
  std::ofstream(out) << "kept\n";
  EXPECT_EQ(runCli("scenario from-recording " + dir + "/text.sqlite -o " + out).exit_code, 2);
  EXPECT_EQ(readTextFile(out), "kept\n");
}

}  // namespace
}  // namespace asr::testing
