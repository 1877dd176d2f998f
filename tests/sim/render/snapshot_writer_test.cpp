// The step pictures end to end: four pictures and a caption file per step and a contact sheet,
// identical bytes for identical input, golden images of the overview, the top view and a camera
// image, and the colours that carry meaning where they belong.
#include "sim/render/snapshot_writer.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/render/camera_view.h"
#include "sim/render/image_io.h"
#include "sim/render/snapshot_style.h"
#include "tests/sim/render/golden.h"
#include "tests/sim/render/step_fixture.h"

namespace asr::sim {
namespace {

// The NBV parameters of the fixture's steps (sampleSearch's: the scenario's).
nbv::NbvParameters runNbv(const testing::StepFixture& f) {
  return nbv::NbvParameters(f.scenario.parameters.nbv, f.scenario.robot);
}

namespace fs = std::filesystem;
using testing::countNear;
using testing::stepFixture;

std::string freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("asr_snapshots_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SnapshotWriter, WritesFourPicturesAndACaptionPerStepAndAContactSheet) {
  auto& f = stepFixture();
  ASSERT_GE(f.steps.size(), 2u);
  const std::string dir = freshDir("files");
  SnapshotWriter writer(f.scenario, *f.constellation, f.meshes, f.map, runNbv(f), dir);
  std::vector<std::vector<std::string>> written;
  for (const StepRecord& step : f.steps) written.push_back(writer.writeStep(step));
  writer.finish();
  for (std::size_t k = 0; k < f.steps.size(); ++k) {
    const StepRecord& step = f.steps[k];
    const auto& paths = written[k];
    ASSERT_EQ(paths.size(), 5u);
    const char* kinds[] = {"overview", "top", "left", "right"};
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(paths[i],
                (fs::path(dir) / "snapshots" / snapshotFileName(step.step, kinds[i])).string());
      EXPECT_TRUE(fs::is_regular_file(paths[i])) << paths[i];
    }
    EXPECT_EQ(paths[4],
              (fs::path(dir) / "snapshots" / snapshotCaptionFileName(step.step)).string());
    const std::string caption = bytesOf(paths[4]);
    EXPECT_EQ(caption.rfind("Step " + std::to_string(step.step), 0), 0u) << caption;
    EXPECT_NE(caption.find("simulated time"), std::string::npos) << caption;
    EXPECT_EQ(readPng(paths[0]).width, 320);
    EXPECT_EQ(readPng(paths[0]).height, 180);
    EXPECT_EQ(readPng(paths[1]).width, 320);
    EXPECT_EQ(readPng(paths[2]).width, 160);
    EXPECT_GT(readPng(paths[2]).height, cameraImageHeight(f.scenario.robot.frustum, 160));
  }
  const std::vector<std::string> sheets = writer.writeContactSheets();
  ASSERT_EQ(sheets.size(), (f.steps.size() + 5) / 6);  // six rows a page
  EXPECT_EQ(sheets.front(), (fs::path(dir) / "contact-sheet-1.png").string());
  const Image image = readPng(sheets.front());
  const int rows = std::min<int>(6, static_cast<int>(f.steps.size()));
  EXPECT_GT(image.height, rows * 200);  // a row of 200 px per step, its label strip above
  EXPECT_EQ(writer.timing().steps, static_cast<int>(f.steps.size()));
  EXPECT_GT(writer.timing().render_s, 0.0);
  EXPECT_GT(writer.timing().encode_s, 0.0);
  fs::remove_all(dir);
}

TEST(SnapshotWriter, FileNamesNumberSteps) {
  EXPECT_EQ(snapshotFileName(3, "top"), "step-03-top.png");
  EXPECT_EQ(snapshotFileName(123, "left"), "step-123-left.png");
  EXPECT_EQ(snapshotCaptionFileName(4), "step-04-caption.txt");
  EXPECT_EQ(contactSheetFileName(2), "contact-sheet-2.png");
}

TEST(SnapshotWriter, SameStepsGiveIdenticalFiles) {
  auto& f = stepFixture();
  std::vector<std::string> first, second;
  const std::string a = freshDir("a"), b = freshDir("b");
  for (const auto& [dir, paths] : {std::pair{a, &first}, std::pair{b, &second}}) {
    SnapshotWriter writer(f.scenario, *f.constellation, f.meshes, f.map, runNbv(f), dir);
    for (const StepRecord& step : f.steps) {
      for (const std::string& p : writer.writeStep(step)) paths->push_back(p);
    }
    for (const std::string& p : writer.writeContactSheets()) paths->push_back(p);
  }
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(bytesOf(first[i]), bytesOf(second[i])) << first[i];
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(SnapshotWriter, WritesTheOverviewAtTheRenderSize) {
  auto& f = stepFixture();
  const std::string dir = freshDir("overview");
  SnapshotWriter writer(f.scenario, *f.constellation, f.meshes, f.map, runNbv(f), dir);
  EXPECT_GT(writer.writeOverview(), 0.0);
  writer.finish();
  const Image overview = readPng((fs::path(dir) / "overview.png").string());
  EXPECT_EQ(overview.width, f.scenario.parameters.render.width);
  EXPECT_EQ(overview.height, f.scenario.parameters.render.height);
  fs::remove_all(dir);
}

// The worker writes the files; a failure there (here: DIR/snapshots is a file) reaches the
// caller through finish(), for this step and every one queued after it.
TEST(SnapshotWriter, AFileTheWorkerCannotWriteIsReportedByFinish) {
  auto& f = stepFixture();
  const std::string dir = freshDir("blocked");
  fs::create_directories(dir);
  std::ofstream(fs::path(dir) / "snapshots") << "not a folder";
  SnapshotWriter writer(f.scenario, *f.constellation, f.meshes, f.map, runNbv(f), dir);
  writer.writeStep(f.steps.front());
  EXPECT_THROW(writer.finish(), std::runtime_error);
  writer.writeStep(f.steps.front());
  EXPECT_THROW(writer.writeContactSheets(), std::runtime_error);
  fs::remove_all(dir);
}

TEST(SnapshotWriter, ContactSheetNeedsAStep) {
  auto& f = stepFixture();
  SnapshotWriter writer(f.scenario, *f.constellation, f.meshes, f.map, runNbv(f),
                        freshDir("empty"));
  EXPECT_THROW(writer.writeContactSheets(), std::logic_error);
}

TEST(SnapshotWriter, PicturesMatchGoldenImages) {
  auto& f = stepFixture();
  SnapshotWriter writer(f.scenario, *f.constellation, f.meshes, f.map, runNbv(f),
                        freshDir("golden"));
  const StepImages images = writer.renderStep(f.steps.front());
  testing::expectMatchesGolden(images.overview, "step_overview.png");
  testing::expectMatchesGolden(images.top, "step_top.png");
  testing::expectMatchesGolden(images.left, "step_left.png");
}

// At a readable size: the view pairs' colours in the overview, every iteration's colour in the
// top view, and the detection boxes in the camera image of a step that detected something.
TEST(SnapshotWriter, ColoursMarkWhatTheyMean) {
  auto& f = stepFixture("C1", 1, 960, 540, 480);
  SnapshotWriter writer(f.scenario, *f.constellation, f.meshes, f.map, runNbv(f),
                        freshDir("colours"));
  const StepRecord& step = f.steps.front();
  ASSERT_TRUE(step.nbv && step.nbv->found);
  ASSERT_FALSE(step.detected.empty());
  const StepImages images = writer.renderStep(step);
  EXPECT_GT(countNear(images.overview, toRgba8(style::kCurrentView)), 50);
  EXPECT_GT(countNear(images.overview, toRgba8(style::kNextBestView)), 50);
  EXPECT_GT(countNear(images.overview, toRgba8(style::kLineOfSight)), 50);
  for (std::size_t k = 0; k < step.nbv->steps.size(); ++k) {
    EXPECT_GT(countNear(images.top, toRgba8(style::iterationColor(k)), 2), 20) << "iteration " << k;
  }
  EXPECT_GT(countNear(images.left, toRgba8(style::kDetected)), 30);
  // A step that detected nothing draws no detection boxes.
  StepRecord nothing = step;
  nothing.detected.clear();
  EXPECT_EQ(countNear(writer.renderStep(nothing).left, toRgba8(style::kDetected)), 0);
}

TEST(SnapshotMode, ParsesItsNames) {
  for (SnapshotMode m : {SnapshotMode::All, SnapshotMode::Final, SnapshotMode::None}) {
    EXPECT_EQ(parseSnapshotMode(toString(m)), m);
  }
  EXPECT_THROW(parseSnapshotMode("every"), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
