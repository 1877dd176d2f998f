// `asr experiments`: the paper's tables written from real runs of C1 and C2 (ASR and US in
// constellations 1-5), and invalid input rejected with exit code 2 and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(ExperimentsCommand, WritesTablesOneToThreeAndEveryRun) {
  const std::string out = makeTempDir();
  const auto r =
      runCli("experiments --scenarios " + std::string(ASR_SOURCE_DIR) + "/scenarios --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"experiments.md", "table1.csv", "table2.csv", "table3.csv", "runs.csv", "steps.csv"}) {
    EXPECT_NE(r.out.find(out + "/" + f), std::string::npos) << f;
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  }
  const std::string md = readTextFile(out + "/experiments.md");
  EXPECT_NE(md.find("| Views (paper) | 69 | 7 | 117 | 6 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Table II"), std::string::npos);
  EXPECT_NE(md.find("## Table III"), std::string::npos);
  EXPECT_EQ(lineCount(readTextFile(out + "/table1.csv")), 1 + 4);
  EXPECT_EQ(lineCount(readTextFile(out + "/table2.csv")), 1 + 5);
  EXPECT_EQ(lineCount(readTextFile(out + "/runs.csv")), 1 + 5 * 2);  // 5 constellations x 2
  const std::string runs = readTextFile(out + "/runs.csv");
  for (const char* run : {"C1,1,asr,", "C1,1,us,", "C1,2,us,", "C2,3,asr,", "C2,5,us,"})
    EXPECT_NE(runs.find(run), std::string::npos) << run;
  EXPECT_NE(r.err.find("asr experiments: C2 constellation 5 us: "), std::string::npos) << r.err;
}

TEST(ExperimentsCommand, RejectsAFolderWithoutTheScenarios) {
  const std::string out = makeTempDir() + "/tables";
  const auto r = runCli("experiments --scenarios " + makeTempDir() + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("C1.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ExperimentsCommand, RejectsAnUnknownAggregation) {
  const std::string out = makeTempDir() + "/tables";
  const auto r = runCli("experiments --scenarios " + std::string(ASR_SOURCE_DIR) +
                        "/scenarios --aggregation median --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--aggregation"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace asr::testing
