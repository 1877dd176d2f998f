#pragma once
// Pictures of every NBV step of a run (docs/rendering.md, Step pictures): for each StepRecord the
// ASR loop hands over, DIR/snapshots/step-NN-overview.png, -top.png, -left.png and -right.png
// (and .svg, .pdf when asked for) and the overview's caption as plain text in step-NN-caption.txt,
// and at the end the paged contact sheet DIR/contact-sheet-1.png, -2.png, ... with a row per step.
// One GL context and one upload of every mesh (and of the occupancy map) serve the whole run.
// Drawing happens on the calling thread (the GL context's); captions, contact-sheet rows, PNG
// encoding and file writes of each step run on a worker thread, one step after another, so the loop
// goes on while a step's pictures are compressed. docs/rendering.md.

#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "core/asr/step_record.h"
#include "core/geometry/occupancy_grid.h"
#include "sim/assets/mesh_loader.h"
#include "sim/render/contact_sheet.h"
#include "sim/render/image.h"
#include "sim/render/overview.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_meshes.h"
#include "sim/render/step_scene.h"
#include "sim/render/text_overlay.h"
#include "sim/render/top_view.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {

// --snapshots: every step as it happens, only the last step at the end, or nothing.
enum class SnapshotMode { All, Final, None };
// "all", "final" or "none"; throws std::invalid_argument listing them otherwise.
SnapshotMode parseSnapshotMode(const std::string& name);
const char* toString(SnapshotMode mode);

// Wall-clock seconds spent so far, for the run report and the speed budget (docs/benchmarks.md).
// The calling thread is busy with pictures for setup_s + render_s +
// wait_s; encode_s is the worker's time, mostly overlapping the loop's own work.
struct SnapshotTiming {
  int steps = 0;        // steps written
  double setup_s = 0;   // the GL context, its shaders and the mesh and map uploads
  double render_s = 0;  // drawing and read-back; the contact sheet, composed and written at the end
  double encode_s = 0;  // worker: captions, contact-sheet rows, PNG encoding, file writes
  double wait_s = 0;    // the calling thread waiting for the worker (finish())
  double callerSeconds() const { return setup_s + render_s + wait_s; }
};

struct StepImages {
  Image overview;  // render.width x render.height, the right 30 % the caption column
  Image top;       // the same
  Image left;      // render.camera_width x the frustum's aspect, plus a caption strip below
  Image right;
};

class SnapshotWriter {
 public:
  // Sizes and the overview camera come from scenario.parameters.render. The scenario, the
  // constellation and the mesh library must outlive the writer; the map is copied into GPU
  // buffers here, inflated by the run's NBV robot_radius as the NBV search inflates it
  // (`run_nbv`, the parameters every step record of the run carries). Throws
  // std::runtime_error if no GL context can be made.
  // Every picture is written in each of `formats` (PNG, SVG, PDF: docs/rendering.md, "Vector
  // output"); throws std::invalid_argument for none.
  SnapshotWriter(const Scenario& scenario, const Constellation& constellation, MeshLibrary& meshes,
                 const OccupancyGrid& map, const nbv::NbvParameters& run_nbv, std::string out_dir,
                 std::vector<FigureFormat> formats = {FigureFormat::Png});

  // The four captioned pictures of a step, without writing anything. Overviews are framed by
  // render.overview_framing ("step": stepOverviewView; "room": overviewView() as it is).
  StepImages renderStep(const StepRecord& step);

  // Draws the step's four pictures and queues their captions, files, caption file (creating
  // DIR/snapshots) and contact-sheet row for the worker. Returns the paths it will write:
  // overview, top, left, right (each in every format, in the formats' order), caption. The files
  // are complete after finish().
  std::vector<std::string> writeStep(const StepRecord& step);

  // Waits until every queued file is written; rethrows the first error of the worker (a file
  // that could not be written), after which nothing more is written.
  void finish();

  // Queues DIR/overview.png (and .svg, .pdf): the constellation at the robot's start, labelled
  // (renderOverview: the scenario's overview direction, framed to the room, render.width x
  // render.height). Drawn with the writer's context, so a run compiles its shaders and uploads
  // its meshes once; its time counts in timing() too.
  // Returns the seconds spent drawing it (for summary.json; its encoding is the worker's).
  double writeOverview();

  // finish(), then writes the contact sheet of the steps written so far, a few rows a page, as
  // DIR/contact-sheet-1.png, -2.png, ... (and .svg), every page in one DIR/contact-sheet.pdf,
  // and returns their paths. Throws std::logic_error if no step was written.
  std::vector<std::string> writeContactSheets();

  ~SnapshotWriter();  // waits for the worker; its errors are only reported by finish()
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  const SnapshotTiming& timing() const { return timing_; }
  const OverviewView& overviewView() const { return view_; }
  const Renderer& renderer() const { return renderer_; }

 private:
  // A step's renders, the top view's grid labels kept apart, and the four captioned pictures.
  struct Renders {
    Image overview;
    LabelledImage top;
    Image left, right;
  };
  struct Captioned {
    VectorCanvas overview, top, left, right;
  };
  Renders renderPictures(const StepRecord& step);  // without captions
  Captioned withCaptions(const Renders& renders, const StepRecord& step) const;
  // Runs `job` on the worker after every job queued before it; its time adds to encode_s.
  void enqueue(std::function<void()> job);

  std::chrono::steady_clock::time_point created_ = std::chrono::steady_clock::now();  // first
  StepScene scene_;
  Renderer renderer_;
  SceneMeshes meshes_;
  TopView top_;
  OverviewView view_;
  int camera_width_;
  int camera_height_;
  std::string out_dir_;
  std::vector<FigureFormat> formats_;
  ContactSheet sheet_;  // touched by worker jobs only, until finish()
  SnapshotTiming timing_;
  std::shared_future<void> last_job_;  // the newest worker job; each waits for the one before
};

// Name of a step's picture: "step-07-overview.png" (two digits, more when needed).
std::string snapshotFileName(int step, const std::string& kind,
                             FigureFormat format = FigureFormat::Png);
// Name of page `page` (1-based) of the contact sheet as PNG or SVG: "contact-sheet-2.png" (the
// PDF is one file of every page, kContactSheetPdf).
std::string contactSheetFileName(int page, FigureFormat format = FigureFormat::Png);
// The contact sheet as one PDF of all its pages.
inline constexpr const char* kContactSheetPdf = "contact-sheet.pdf";
// Name of a step's caption file: "step-07-caption.txt".
std::string snapshotCaptionFileName(int step);

// Caption lines as plain text, one per line (swatches dropped).
std::string captionText(const std::vector<TextLine>& lines);

}  // namespace asr::sim
