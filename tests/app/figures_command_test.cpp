// `asr figures`: six figures as PNG, SVG and PDF plus caption, laid out at the paper's column or
// text width, the same bytes for the same seed, and invalid input rejected before anything is
// written. Panels are small (240 px) and PNGs at 72 dpi to keep the runs short.
#include <gtest/gtest.h>

#include <cstdlib>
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
    r.result = runCli("figures --scenarios " + kScenarios +
                      " --panel-width 240 --format png,svg,pdf --dpi 72 --out " + r.dir);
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
    EXPECT_GE(image.width, 252) << name;         // points at 72 dpi
    EXPECT_GE(image.height, 100) << name;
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

// At 72 dpi a PNG's pixels are the figure's points: Fig. 8 is a column wide (252 pt), the rest
// span the text (516 pt). Fig. 4's three panels of aspect 8:5 make it one row high.
TEST(FiguresCommand, FiguresHaveThePapersWidths) {
  const FiguresRun& run = figuresRun(0);
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  for (const char* name : kFigures) {
    const sim::Image png = sim::readPng(run.dir + "/" + name + ".png");
    EXPECT_EQ(png.width, std::string(name) == "fig8" ? 252 : 516) << name;
  }
  const sim::Image fig4 = sim::readPng(run.dir + "/fig4.png");
  const double panel_pt = (516 - 2 * 4) / 3.0;
  EXPECT_NEAR(fig4.height, panel_pt * 5 / 8 + 12, 3);
}

// The PDF renders (pdftoppm, as a reader would) to the PNG's size and is not blank; the SVG is
// an SVG of that size in points, its text kept as text (glyphs), its renders embedded.
TEST(FiguresCommand, VectorFilesOpenAtThePngsSize) {
  const FiguresRun& run = figuresRun(0);
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  for (const char* name : kFigures) {
    const std::string stem = run.dir + "/" + name;
    const sim::Image png = sim::readPng(stem + ".png");
    ASSERT_EQ(
        std::system(("pdftoppm -png -r 72 -singlefile " + stem + ".pdf " + stem + "-pdf").c_str()),
        0)
        << name;
    const sim::Image from_pdf = sim::readPng(stem + "-pdf.png");
    EXPECT_EQ(from_pdf.width, png.width) << name;
    EXPECT_EQ(from_pdf.height, png.height) << name;
    int differing = 0;  // the same drawing: only anti-aliasing differs
    for (std::size_t i = 0; i < png.rgba.size() && png.rgba.size() == from_pdf.rgba.size(); ++i)
      differing += std::abs(int(png.rgba[i]) - int(from_pdf.rgba[i])) > 64;
    EXPECT_LT(differing, static_cast<int>(png.rgba.size() / 10)) << name;
    const std::string svg = bytesOf(stem + ".svg");
    EXPECT_NE(svg.find("width=\"" + std::to_string(png.width) + "pt\""), std::string::npos)
        << svg.substr(0, 300);
    EXPECT_NE(svg.find("<image"), std::string::npos) << name;
    EXPECT_NE(svg.find("glyph"), std::string::npos) << name;
  }
}

// The PDFs' titles and legends are text (pdftotext reads them back), not pixels.
TEST(FiguresCommand, PdfTextIsText) {
  const FiguresRun& run = figuresRun(0);
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  const auto textOf = [&](const std::string& name) {
    const std::string pdf = run.dir + "/" + name + ".pdf", txt = run.dir + "/" + name + "-pdf.txt";
    EXPECT_EQ(std::system(("pdftotext " + pdf + " " + txt).c_str()), 0) << name;
    return bytesOf(txt);
  };
  EXPECT_NE(textOf("fig4").find("1: position samples"), std::string::npos);
  EXPECT_NE(textOf("fig5").find("Legend"), std::string::npos);
  EXPECT_NE(textOf("fig7").find("relations, all matched"), std::string::npos);
  EXPECT_NE(textOf("fig9").find("4: US in C2"), std::string::npos);
}

TEST(FiguresCommand, SameSeedGivesIdenticalFiles) {
  const FiguresRun& a = figuresRun(0);
  const FiguresRun& b = figuresRun(1);
  ASSERT_EQ(a.result.exit_code, 0) << a.result.err;
  ASSERT_EQ(b.result.exit_code, 0) << b.result.err;
  for (const char* name : kFigures) {
    for (const char* ext : {".png", ".svg", ".pdf", ".txt"}) {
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

TEST(FiguresCommand, BadFormatsAndResolutionsWriteNothing) {
  const std::string out = makeTempDir() + "/never";
  const auto format =
      runCli("figures --scenarios " + kScenarios + " --format png,eps --out " + out);
  EXPECT_EQ(format.exit_code, 2) << format.err;
  EXPECT_NE(format.err.find("'eps'"), std::string::npos) << format.err;
  const auto dpi = runCli("figures --scenarios " + kScenarios + " --dpi 5000 --out " + out);
  EXPECT_EQ(dpi.exit_code, 2) << dpi.err;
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
