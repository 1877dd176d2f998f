// `asr run --snapshots all|final|none`: the pictures and caption of every NBV step (or only the
// last) in DIR/snapshots/ and the contact sheet, written by the ASR loop's step observer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/render/image_io.h"
#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

namespace fs = std::filesystem;

const std::string kC1 = std::string(ASR_SOURCE_DIR) + "/scenarios/C1.yaml";

std::set<std::string> snapshotFiles(const std::string& dir) {
  std::set<std::string> names;
  if (!fs::exists(dir + "/snapshots")) return names;
  for (const auto& e : fs::directory_iterator(dir + "/snapshots")) {
    names.insert(e.path().filename().string());
  }
  return names;
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunSnapshots, AllWritesEveryStepAndAContactSheet) {
  const std::string out = makeTempDir();
  const auto r = runCli("run " + kC1 + " --snapshots all --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::set<std::string> files = snapshotFiles(out);
  ASSERT_FALSE(files.empty());
  int steps = 0;
  for (int step = 1; files.count("step-0" + std::to_string(step) + "-overview.png"); ++step) {
    const std::string prefix = out + "/snapshots/step-0" + std::to_string(step) + "-";
    for (const char* kind : {"overview", "top", "left", "right"}) {
      EXPECT_GT(sim::readPng(prefix + kind + ".png").width, 0) << prefix << kind;
    }
    EXPECT_EQ(bytesOf(prefix + "caption.txt").rfind("Step " + std::to_string(step), 0), 0u);
    ++steps;
  }
  EXPECT_GE(steps, 2);
  EXPECT_EQ(files.size(), static_cast<std::size_t>(5 * steps));  // nothing else
  const sim::Image sheet = sim::readPng(out + "/contact-sheet.png");
  EXPECT_GT(sheet.height, steps * 200);  // a row per step
  EXPECT_NE(r.out.find(out + "/contact-sheet.png"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("asr run: pictures: " + std::to_string(steps) + " steps"), std::string::npos)
      << r.err;

  // The same seed gives the same pictures.
  const std::string again = makeTempDir();
  ASSERT_EQ(runCli("run " + kC1 + " --snapshots all --out " + again).exit_code, 0);
  EXPECT_EQ(bytesOf(out + "/contact-sheet.png"), bytesOf(again + "/contact-sheet.png"));
  EXPECT_EQ(bytesOf(out + "/snapshots/step-01-overview.png"),
            bytesOf(again + "/snapshots/step-01-overview.png"));
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST(RunSnapshots, FinalWritesOnlyTheLastStep) {
  const std::string all = makeTempDir(), final_only = makeTempDir();
  ASSERT_EQ(runCli("run " + kC1 + " --snapshots all --out " + all).exit_code, 0);
  const auto r = runCli("run " + kC1 + " --snapshots final --out " + final_only);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::set<std::string> files = snapshotFiles(final_only);
  ASSERT_EQ(files.size(), 5u);
  const std::string last = *snapshotFiles(all).rbegin();  // step-NN-top.png of the last step
  const std::string prefix = last.substr(0, last.find('-', 5) + 1);
  EXPECT_TRUE(files.count(prefix + "overview.png")) << prefix;
  EXPECT_EQ(bytesOf(all + "/snapshots/" + prefix + "overview.png"),
            bytesOf(final_only + "/snapshots/" + prefix + "overview.png"));
  EXPECT_TRUE(fs::exists(final_only + "/contact-sheet.png"));
  fs::remove_all(all);
  fs::remove_all(final_only);
}

TEST(RunSnapshots, NoneWritesNoPictures) {
  const std::string out = makeTempDir();
  const auto r = runCli("run " + kC1 + " --snapshots none --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out + "/snapshots"));
  EXPECT_FALSE(fs::exists(out + "/contact-sheet.png"));
  EXPECT_FALSE(fs::exists(out + "/overview.png"));
  EXPECT_TRUE(fs::exists(out + "/run.json"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace asr::testing
