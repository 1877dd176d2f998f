#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

TEST(NbvCommand, GeneratedProblemIsSolvedWithTheDocumentedKeys) {
  const std::string dir = makeTempDir();
  const auto gen = runCli("nbv --generate c2-like --seed 3 -o " + dir + "/p.yaml");
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const auto r = runCli("nbv " + dir + "/p.yaml --json --repeat 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"view", "objects", "configuration", "utility", "costs", "reward",
                          "candidates_rated", "timing"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["candidates_rated"].get<long>(), 0);
  EXPECT_FALSE(j["objects"].empty());
  EXPECT_GE(j["timing"]["median_ms"].get<double>(), 0.0);
  EXPECT_GT(j["timing"]["index_ms"].get<double>(), 0.0);
  // Same problem, same answer.
  const auto again = runCli("nbv " + dir + "/p.yaml --json");
  EXPECT_EQ(nlohmann::json::parse(again.out)["view"], j["view"]);
  std::filesystem::remove_all(dir);
}

TEST(NbvCommand, MalformedProblemIsInvalidInput) {
  const auto r = runCli("nbv " + std::string(ASR_TEST_DATA_DIR) + "/objects/nan_quaternion.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nan_quaternion.yaml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace asr::testing
