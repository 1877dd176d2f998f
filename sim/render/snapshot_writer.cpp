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

std::string snapshotFileName(int step, const std::string& kind, FigureFormat format) {
  return stepPrefix(step) + kind + "." + extensionOf(format);
}

std::string snapshotCaptionFileName(int step) { return stepPrefix(step) + "caption.txt"; }

std::string captionText(const std::vector<TextLine>& lines) {
  std::string text;
  for (const TextLine& line : lines) text += line.text + "\n";
  return text;
}

SnapshotWriter::SnapshotWriter(const Scenario& scenario, const Constellation& constellation,
                               MeshLibrary& meshes, const OccupancyGrid& map,
                               const nbv::NbvParameters& run_nbv, std::string out_dir,
                               std::vector<FigureFormat> formats)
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
      out_dir_(std::move(out_dir)),
      formats_(std::move(formats)) {
  if (formats_.empty()) throw std::invalid_argument("SnapshotWriter: no picture format");
  timing_.setup_s = secondsSince(created_);
}

SnapshotWriter::Renders SnapshotWriter::renderPictures(const StepRecord& step) {
  const auto& rp = scene_.scenario.parameters.render;
  const int picture_width = rp.width - captionColumnWidth(rp.width);
  const OverviewView view = rp.overview_framing == OverviewFraming::Room
                                ? view_
                                : stepOverviewView(scene_, step, view_, picture_width, rp.height);
  Renders images;
  images.overview =
      renderStepOverview(renderer_, meshes_, scene_, step, view, picture_width, rp.height);
  images.top = top_.render(renderer_, meshes_, scene_, step, picture_width, rp.height, std::nullopt,
                           Antialiasing::None, markLabelFontPx(rp.height));
  images.left = renderCameraView(renderer_, meshes_, scene_, step.cameras_reached.X_WL,
                                 *step.catalogue, step.detected, camera_width_, camera_height_);
  images.right = renderCameraView(renderer_, meshes_, scene_, step.cameras_reached.X_WRc,
                                  *step.catalogue, step.detected, camera_width_, camera_height_);
  return images;
}

SnapshotWriter::Captioned SnapshotWriter::withCaptions(const Renders& images,
                                                       const StepRecord& step) const {
  const int column = captionColumnWidth(scene_.scenario.parameters.render.width);
  return {
      captionColumnCanvas({images.overview, {}}, column, overviewCaption(step), overviewLegend()),
      captionColumnCanvas(images.top, column, topViewCaption(step), topViewLegend(step)),
      captionStripCanvas(images.left, cameraCaption(step, "left")),
      captionStripCanvas(images.right, cameraCaption(step, "right"))};
}

StepImages SnapshotWriter::renderStep(const StepRecord& step) {
  const auto t0 = Clock::now();
  const Captioned c = withCaptions(renderPictures(step), step);
  StepImages images{c.overview.raster(), c.top.raster(), c.left.raster(), c.right.raster()};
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
  auto images = std::make_shared<Renders>(renderPictures(step));
  timing_.render_s += secondsSince(t0);

  const std::filesystem::path dir = std::filesystem::path(out_dir_) / "snapshots";
  std::vector<std::string> paths;
  for (const char* kind : {"overview", "top", "left", "right"})
    for (const FigureFormat f : formats_)
      paths.push_back((dir / snapshotFileName(step.step, kind, f)).string());
  paths.push_back((dir / snapshotCaptionFileName(step.step)).string());
  ++timing_.steps;
  enqueue([this, images, step, dir, paths] {
    // The contact sheet shows the pictures without captions, which would be unreadable there;
    // its row label says what matters.
    const Image top = withLabels(images->top);
    sheet_.addRow(contactSheetLabel(step),
                  {&images->overview, &top, &images->left, &images->right});
    const Captioned c = withCaptions(*images, step);
    std::filesystem::create_directories(dir);
    std::size_t next = 0;
    for (const VectorCanvas* picture : {&c.overview, &c.top, &c.left, &c.right})
      for (const FigureFormat f : formats_) picture->write(f, paths[next++]);
    writeFileAtomically(paths[next], captionText(overviewCaption(step)));
  });
  return paths;
}

double SnapshotWriter::writeOverview() {
  const auto& rp = scene_.scenario.parameters.render;
  const auto t0 = Clock::now();
  auto overview = std::make_shared<OverviewPicture>(renderOverview(
      renderer_, meshes_, scene_.scenario, scene_.constellation, rp.width, rp.height));
  const double drawing_s = secondsSince(t0);
  timing_.render_s += drawing_s;
  const std::string dir = out_dir_;
  enqueue([this, overview, dir] {
    std::filesystem::create_directories(dir);
    writeFigure(overviewCanvas(*overview), (std::filesystem::path(dir) / "overview").string(),
                formats_);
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
  std::vector<VectorCanvas> pages;
  for (int page = 0; page < sheet_.pages(); ++page) pages.push_back(sheet_.pageCanvas(page));
  std::vector<std::string> paths;
  const auto pathOf = [&](const std::string& name) {
    return (std::filesystem::path(out_dir_) / name).string();
  };
  for (const FigureFormat f : formats_) {
    if (f == FigureFormat::Pdf) {  // a paged format: one file of every page
      std::vector<const VectorCanvas*> all;
      for (const VectorCanvas& page : pages) all.push_back(&page);
      paths.push_back(pathOf(kContactSheetPdf));
      VectorCanvas::writePdf(all, paths.back());
      continue;
    }
    for (std::size_t page = 0; page < pages.size(); ++page) {
      paths.push_back(pathOf(contactSheetFileName(static_cast<int>(page) + 1, f)));
      pages[page].write(f, paths.back());
    }
  }
  timing_.render_s += secondsSince(t0);
  return paths;
}

std::string contactSheetFileName(int page, FigureFormat format) {
  return "contact-sheet-" + std::to_string(page) + "." + extensionOf(format);
}

}  // namespace asr::sim
