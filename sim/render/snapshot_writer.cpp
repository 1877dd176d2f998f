#include "sim/render/snapshot_writer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "sim/io/atomic_file.h"
#include "sim/render/camera_view.h"
#include "sim/render/image_io.h"
#include "sim/render/snapshot_captions.h"
#include "sim/render/snapshot_layout.h"
#include "sim/render/step_overview.h"

namespace asr::sim {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

SnapshotMode parseSnapshotMode(const std::string& name) {
  if (name == "all") return SnapshotMode::All;
  if (name == "final") return SnapshotMode::Final;
  if (name == "none") return SnapshotMode::None;
  throw std::invalid_argument("snapshot mode '" + name + "': expected all, final or none");
}

const char* toString(SnapshotMode mode) {
  switch (mode) {
    case SnapshotMode::All:
      return "all";
    case SnapshotMode::Final:
      return "final";
    case SnapshotMode::None:
      return "none";
  }
  return "?";
}

namespace {
std::string stepPrefix(int step) {
  char prefix[32];
  std::snprintf(prefix, sizeof prefix, "step-%02d-", step);
  return prefix;
}
}  // namespace

std::string snapshotFileName(int step, const std::string& kind) {
  return stepPrefix(step) + kind + ".png";
}

std::string snapshotCaptionFileName(int step) { return stepPrefix(step) + "caption.txt"; }

std::string captionText(const std::vector<TextLine>& lines) {
  std::string text;
  for (const TextLine& line : lines) text += line.text + "\n";
  return text;
}

SnapshotWriter::SnapshotWriter(const Scenario& scenario, const Constellation& constellation,
                               MeshLibrary& meshes, const OccupancyGrid& map,
                               const nbv::NbvParameters& run_nbv, std::string out_dir)
    : scene_{scenario, constellation},
      renderer_(std::max(scenario.parameters.render.width, scenario.parameters.render.camera_width),
                std::max(scenario.parameters.render.height,
                         cameraImageHeight(scenario.robot.frustum,
                                           scenario.parameters.render.camera_width))),
      meshes_(renderer_, meshes),
      top_(renderer_, map, run_nbv.robot_radius),
      view_(defaultOverviewView(scenario)),
      camera_width_(scenario.parameters.render.camera_width),
      camera_height_(cameraImageHeight(scenario.robot.frustum, camera_width_)),
      out_dir_(std::move(out_dir)) {
  timing_.setup_s = secondsSince(created_);
}

StepImages SnapshotWriter::renderPictures(const StepRecord& step) {
  const auto& rp = scene_.scenario.parameters.render;
  const int picture_width = rp.width - captionColumnWidth(rp.width);
  const double aspect = static_cast<double>(picture_width) / rp.height;
  const OverviewView view = rp.overview_framing == OverviewFraming::Room
                                ? view_
                                : stepOverviewView(scene_, step, view_, aspect);
  StepImages images;
  images.overview =
      renderStepOverview(renderer_, meshes_, scene_, step, view, picture_width, rp.height);
  images.top = top_.render(renderer_, meshes_, scene_, step, picture_width, rp.height);
  images.left = renderCameraView(renderer_, meshes_, scene_, step.cameras_reached.X_WL,
                                 *step.catalogue, step.detected, camera_width_, camera_height_);
  images.right = renderCameraView(renderer_, meshes_, scene_, step.cameras_reached.X_WRc,
                                  *step.catalogue, step.detected, camera_width_, camera_height_);
  return images;
}

void SnapshotWriter::addCaptions(StepImages& images, const StepRecord& step) const {
  const int column = captionColumnWidth(scene_.scenario.parameters.render.width);
  images.overview =
      withCaptionColumn(images.overview, column, overviewCaption(step), overviewLegend());
  images.top = withCaptionColumn(images.top, column, topViewCaption(step), topViewLegend(step));
  images.left = withCaptionStrip(images.left, cameraCaption(step, "left"));
  images.right = withCaptionStrip(images.right, cameraCaption(step, "right"));
}

StepImages SnapshotWriter::renderStep(const StepRecord& step) {
  const auto t0 = Clock::now();
  StepImages images = renderPictures(step);
  addCaptions(images, step);
  timing_.render_s += secondsSince(t0);
  return images;
}

void SnapshotWriter::enqueue(std::function<void()> job) {
  // Each job first waits for the one before it (and so rethrows its error): one worker at a
  // time, steps written in order, and the first failure ends the chain.
  std::shared_future<void> previous = last_job_;
  last_job_ = std::async(std::launch::async, [this, previous, job = std::move(job)] {
                if (previous.valid()) previous.get();
                const auto t0 = Clock::now();
                job();
                timing_.encode_s += secondsSince(t0);
              }).share();
}

void SnapshotWriter::finish() {
  if (!last_job_.valid()) return;
  const auto t0 = Clock::now();
  last_job_.wait();
  timing_.wait_s += secondsSince(t0);
  last_job_.get();
}

SnapshotWriter::~SnapshotWriter() {
  if (last_job_.valid()) last_job_.wait();
}

std::vector<std::string> SnapshotWriter::writeStep(const StepRecord& step) {
  const auto t0 = Clock::now();
  auto images = std::make_shared<StepImages>(renderPictures(step));
  timing_.render_s += secondsSince(t0);

  const std::filesystem::path dir = std::filesystem::path(out_dir_) / "snapshots";
  std::vector<std::string> paths;
  for (const char* kind : {"overview", "top", "left", "right"}) {
    paths.push_back((dir / snapshotFileName(step.step, kind)).string());
  }
  paths.push_back((dir / snapshotCaptionFileName(step.step)).string());
  ++timing_.steps;
  enqueue([this, images, step, dir, paths] {
    // The contact sheet shows the pictures without captions, which would be unreadable there;
    // its row label says what matters.
    sheet_.addRow(contactSheetLabel(step),
                  {&images->overview, &images->top, &images->left, &images->right});
    addCaptions(*images, step);
    std::filesystem::create_directories(dir);
    const Image* files[] = {&images->overview, &images->top, &images->left, &images->right};
    for (int i = 0; i < 4; ++i) writePng(*files[i], paths[i]);
    writeFileAtomically(paths[4], captionText(overviewCaption(step)));
  });
  return paths;
}

double SnapshotWriter::writeOverview() {
  const auto& rp = scene_.scenario.parameters.render;
  const auto t0 = Clock::now();
  auto overview = std::make_shared<Image>(
      renderOverview(renderer_, meshes_, scene_.scenario, scene_.constellation, rp.width, rp.height)
          .image);
  const double drawing_s = secondsSince(t0);
  timing_.render_s += drawing_s;
  const std::string dir = out_dir_;
  enqueue([overview, dir] {
    std::filesystem::create_directories(dir);
    writePng(*overview, (std::filesystem::path(dir) / "overview.png").string());
  });
  return drawing_s;
}

std::vector<std::string> SnapshotWriter::writeContactSheets() {
  finish();
  if (sheet_.rows() == 0) {
    throw std::logic_error("SnapshotWriter::writeContactSheets: no step was written");
  }
  auto t0 = Clock::now();
  std::filesystem::create_directories(out_dir_);
  std::vector<std::string> paths;
  for (int page = 0; page < sheet_.pages(); ++page) {
    paths.push_back((std::filesystem::path(out_dir_) / contactSheetFileName(page + 1)).string());
    writePng(sheet_.composePage(page), paths.back());
  }
  timing_.render_s += secondsSince(t0);
  return paths;
}

std::string contactSheetFileName(int page) {
  return "contact-sheet-" + std::to_string(page) + ".png";
}

}  // namespace asr::sim
