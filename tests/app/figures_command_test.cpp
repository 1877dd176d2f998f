// `asr figures`: six figures as PNG plus caption, the same bytes for the same seed, and invalid
// input rejected before anything is written. Panels are small (240 px) to keep the runs short.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/render/image_io.h"
#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(ASR_SOURCE_DIR) + "/scenarios";
const char* const kFigures[] = {"fig4", "fig5", "fig6", "fig7", "fig8", "fig9"};

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One run of `asr figures` into a fresh folder, shared by the tests of this program.
struct FiguresRun {
  std::string dir;
  CliResult result;
};

const FiguresRun& figuresRun(int which) {
  static FiguresRun runs[2];
  FiguresRun& r = runs[which];
  if (r.dir.empty()) {
    r.dir = makeTempDir() + "/figures";
    r.result = runCli("figures --scenarios " + kScenarios + " --panel-width 240 --out " + r.dir);
  }
  return r;
}

TEST(FiguresCommand, WritesSixFiguresWithCaptions) {
  const FiguresRun& run = figuresRun(0);
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  for (const char* name : kFigures) {
    const std::string png = run.dir + "/" + name + ".png";
    const std::string txt = run.dir + "/" + name + ".txt";
    EXPECT_NE(run.result.out.find(png), std::string::npos) << run.result.out;
    EXPECT_NE(run.result.out.find(txt), std::string::npos) << run.result.out;
    const sim::Image image = sim::readPng(png);  // throws for a missing or broken file
    EXPECT_GE(image.width, 240) << name;
    EXPECT_GE(image.height, 150) << name;
    // A figure is more than its white page: some pixels are far from white.
    int inked = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const sim::Rgba8 p = image.at(x, y);
        inked += p.r + p.g + p.b < 450 ? 1 : 0;
      }
    EXPECT_GT(inked, image.width * image.height / 20) << name;
    const std::string caption = bytesOf(txt);
    const std::string number = std::string(name).substr(3);
    EXPECT_EQ(caption.rfind("Fig. " + number + " analogue", 0), 0u) << caption;
    EXPECT_NE(caption.find("\n1"), std::string::npos) << caption;  // panel 1 is described
    EXPECT_NE(caption.find("constellation"), std::string::npos) << caption;
  }
}

TEST(FiguresCommand, PanelsFollowTheLayout) {
  const FiguresRun& run = figuresRun(0);
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  // 240 x 150 panels, 8 px gaps: Fig. 4 has three in a row, Fig. 8 two in a column.
  const sim::Image fig4 = sim::readPng(run.dir + "/fig4.png");
  EXPECT_EQ(fig4.width, 3 * 240 + 4 * 8);
  EXPECT_EQ(fig4.height, 150 + 2 * 8);
  const sim::Image fig8 = sim::readPng(run.dir + "/fig8.png");
  EXPECT_EQ(fig8.width, 240 + 2 * 8);
  EXPECT_EQ(fig8.height, 2 * 150 + 3 * 8);
}

TEST(FiguresCommand, SameSeedGivesIdenticalFiles) {
  const FiguresRun& a = figuresRun(0);
  const FiguresRun& b = figuresRun(1);
  ASSERT_EQ(a.result.exit_code, 0) << a.result.err;
  ASSERT_EQ(b.result.exit_code, 0) << b.result.err;
  for (const char* name : kFigures) {
    for (const char* ext : {".png", ".txt"}) {
      const std::string file = std::string(name) + ext;
      EXPECT_EQ(bytesOf(a.dir + "/" + file), bytesOf(b.dir + "/" + file)) << file;
    }
  }
}

TEST(FiguresCommand, MissingScenariosWriteNothing) {
  const std::string out = makeTempDir() + "/never";
  const auto r = runCli("figures --scenarios " + makeTempDir() + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("C1.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(FiguresCommand, TinyPanelsAreRejected) {
  const std::string out = makeTempDir() + "/never";
  const auto r = runCli("figures --panel-width 100 --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace asr::testing
