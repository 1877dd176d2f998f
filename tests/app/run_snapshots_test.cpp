// `asr run --snapshots all|final|none`: the pictures and caption of every NBV step (or only the
// last) in DIR/snapshots/ and the contact sheet, written by the ASR loop's step observer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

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

// The number of distinct colours of `image`: a drawn picture has many, a blank one one.
std::size_t colourCount(const sim::Image& image) {
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
    colours.insert(image.rgba[i] | image.rgba[i + 1] << 8 | image.rgba[i + 2] << 16);
  return colours.size();
}

// C1.yaml's render section: 1280 x 720 overview and top view; camera images 640 wide (the
// default) and 640 tan(10 deg) / tan(15 deg) = 421 high for the 30 x 20 deg frustum, plus the
// caption strip below.
constexpr int kWidth = 1280, kHeight = 720, kCameraWidth = 640;
const int kCameraHeight = static_cast<int>(
    std::lround(kCameraWidth * std::tan(10 * M_PI / 180) / std::tan(15 * M_PI / 180)));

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
    for (const char* kind : {"overview", "top"}) {
      const sim::Image image = sim::readPng(prefix + kind + ".png");
      EXPECT_EQ(image.width, kWidth) << prefix << kind;
      EXPECT_EQ(image.height, kHeight) << prefix << kind;
      EXPECT_GT(colourCount(image), 64u) << prefix << kind;
    }
    const sim::Image left = sim::readPng(prefix + "left.png");
    const sim::Image right = sim::readPng(prefix + "right.png");
    for (const sim::Image* camera : {&left, &right}) {
      EXPECT_EQ(camera->width, kCameraWidth) << prefix;
      EXPECT_GT(camera->height, kCameraHeight) << prefix;      // the strip below the image
      EXPECT_LT(camera->height, 2 * kCameraHeight) << prefix;  // a strip, not a second image
      EXPECT_GT(colourCount(*camera), 16u) << prefix;
    }
    EXPECT_EQ(left.height, right.height);
    EXPECT_NE(left.rgba, right.rgba) << prefix << ": the cameras stand apart";
    EXPECT_EQ(bytesOf(prefix + "caption.txt").rfind("Step " + std::to_string(step), 0), 0u);
    ++steps;
  }
  EXPECT_GE(steps, 2);
  EXPECT_EQ(files.size(), static_cast<std::size_t>(5 * steps));  // nothing else
  EXPECT_NE(bytesOf(out + "/snapshots/step-01-overview.png"),
            bytesOf(out + "/snapshots/step-02-overview.png"));
  const sim::Image sheet = sim::readPng(out + "/contact-sheet-1.png");
  EXPECT_GT(sheet.height, steps * 200);  // a row per step (C1 has fewer than a page's six)
  EXPECT_FALSE(fs::exists(out + "/contact-sheet-2.png"));
  EXPECT_NE(r.out.find(out + "/contact-sheet-1.png"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("asr run: pictures: " + std::to_string(steps) + " steps"), std::string::npos)
      << r.err;
  // The pictures' time is reported apart and counted in no state (docs/asr-loop.md).
  const auto run = nlohmann::json::parse(readTextFile(out + "/run.json"));
  const auto& pictures = run["pictures"];
  EXPECT_EQ(pictures["steps"], steps);
  EXPECT_GT(pictures["render_s"].get<double>(), 0.0);
  EXPECT_GT(pictures["encode_s"].get<double>(), 0.0);
  const double in_loop_s = pictures["observers_wall_s"].get<double>();
  double states_s = 0;
  for (const auto& [name, state] : run["states"].items())
    states_s += state["count"].get<int>() * state["avg_wall_s"].get<double>();
  EXPECT_NEAR(run["wall_time_s"].get<double>(), states_s, 0.05);
  // Drawing a step's four pictures takes far longer than recognising C1's four boxes: with the
  // pictures inside SCENE_RECOGNITION its average would exceed the drawing time per step.
  EXPECT_LT(run["states"]["SCENE_RECOGNITION"]["avg_wall_s"].get<double>(),
            0.1 * in_loop_s / steps);

  // The same seed gives the same pictures.
  const std::string again = makeTempDir();
  ASSERT_EQ(runCli("run " + kC1 + " --snapshots all --out " + again).exit_code, 0);
  EXPECT_EQ(bytesOf(out + "/contact-sheet-1.png"), bytesOf(again + "/contact-sheet-1.png"));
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
  EXPECT_TRUE(fs::exists(final_only + "/contact-sheet-1.png"));
  fs::remove_all(all);
  fs::remove_all(final_only);
}

TEST(RunSnapshots, NoneWritesNoPictures) {
  const std::string out = makeTempDir();
  const auto r = runCli("run " + kC1 + " --snapshots none --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out + "/snapshots"));
  EXPECT_FALSE(fs::exists(out + "/contact-sheet-1.png"));
  EXPECT_FALSE(fs::exists(out + "/overview.png"));
  const auto run = nlohmann::json::parse(readTextFile(out + "/run.json"));
  EXPECT_EQ(run["pictures"]["steps"], 0);
  EXPECT_EQ(run["pictures"]["render_s"], 0.0);
  EXPECT_EQ(run["pictures"]["setup_s"], 0.0);
  fs::remove_all(out);
}

// --format png,svg,pdf: every picture three times (overview, step pictures, contact sheet: its
// pages as PNG and SVG, one PDF of all); each PDF page renders (pdftoppm, as a reader would) to
// its PNG's size with the same content, each SVG is an SVG of that size with its text as glyphs;
// --force clears the vector files too.
TEST(RunSnapshots, PicturesAreWrittenAsPngSvgAndPdf) {
  const std::string out = makeTempDir();
  const auto r = runCli("run " + kC1 + " --format png,svg,pdf --replay off --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> stems{"overview", "contact-sheet-1"};
  for (const char* kind : {"overview", "top", "left", "right"})
    stems.push_back(std::string("snapshots/step-01-") + kind);
  const auto pdfOf = [&](const std::string& stem) {
    return out + "/" + (stem == "contact-sheet-1" ? std::string("contact-sheet") : stem) + ".pdf";
  };
  for (const std::string& stem : stems) {
    for (const std::string& path :
         {out + "/" + stem + ".png", out + "/" + stem + ".svg", pdfOf(stem)}) {
      EXPECT_TRUE(fs::exists(path)) << path;
      if (stem.rfind("snapshots", 0) != 0) {  // the run lists its folder's files, not the steps'
        EXPECT_NE(r.out.find(path), std::string::npos) << path;
      }
    }
    const sim::Image png = sim::readPng(out + "/" + stem + ".png");
    const std::string rendered = out + "/rendered";
    ASSERT_EQ(std::system(
                  ("pdftoppm -png -r 72 -f 1 -singlefile " + pdfOf(stem) + " " + rendered).c_str()),
              0)
        << stem;
    const sim::Image from_pdf = sim::readPng(rendered + ".png");
    ASSERT_EQ(from_pdf.width, png.width) << stem;
    ASSERT_EQ(from_pdf.height, png.height) << stem;
    int differing = 0;  // the same drawing: the two rasterise text a little differently
    for (std::size_t i = 0; i < png.rgba.size(); ++i)
      differing += std::abs(int(png.rgba[i]) - int(from_pdf.rgba[i])) > 64;
    EXPECT_LT(differing, static_cast<int>(png.rgba.size() / 20)) << stem;
    const std::string svg = bytesOf(out + "/" + stem + ".svg");
    EXPECT_NE(svg.find("width=\"" + std::to_string(png.width) + "pt\""), std::string::npos) << stem;
    EXPECT_NE(svg.find("<image"), std::string::npos) << stem;
    EXPECT_NE(svg.find("glyph"), std::string::npos) << stem;  // captions, labels as text
  }
  // The captions and labels of the PDFs are text (pdftotext reads them back), not pixels.
  const auto textOf = [&](const std::string& pdf) {
    EXPECT_EQ(std::system(("pdftotext " + pdf + " " + out + "/text.txt").c_str()), 0) << pdf;
    return bytesOf(out + "/text.txt");
  };
  EXPECT_NE(textOf(out + "/snapshots/step-01-top.pdf").find("Step 1 | top view"),
            std::string::npos);
  EXPECT_NE(textOf(out + "/snapshots/step-01-left.pdf").find("left camera"), std::string::npos);
  EXPECT_NE(textOf(out + "/overview.pdf").find("C1, constellation 1"), std::string::npos);
  EXPECT_NE(textOf(out + "/contact-sheet.pdf").find("Step 1, t ="), std::string::npos);
  // The PNGs are those of a PNG-only run.
  const std::string png_only = makeTempDir();
  ASSERT_EQ(runCli("run " + kC1 + " --replay off --out " + png_only).exit_code, 0);
  for (const std::string& stem : stems)
    EXPECT_EQ(bytesOf(out + "/" + stem + ".png"), bytesOf(png_only + "/" + stem + ".png")) << stem;

  ASSERT_EQ(runCli("run " + kC1 + " --snapshots none --force --out " + out).exit_code, 0);
  EXPECT_FALSE(fs::exists(out + "/contact-sheet-1.svg"));
  EXPECT_FALSE(fs::exists(out + "/contact-sheet.pdf"));
  EXPECT_FALSE(fs::exists(out + "/overview.pdf"));
  const auto bad = runCli("run " + kC1 + " --format png,tiff --out " + makeTempDir() + "/x");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("'tiff'"), std::string::npos) << bad.err;
  fs::remove_all(out);
  fs::remove_all(png_only);
}

}  // namespace
}  // namespace asr::testing
