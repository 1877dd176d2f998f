#pragma once
// Pictures of every NBV step of a run (issue 7 parts 2 and 4): for each StepRecord the ASR loop
// hands over, DIR/snapshots/step-NN-overview.png, -top.png, -left.png and -right.png and the
// overview's caption as plain text in step-NN-caption.txt, and at
// the end one contact sheet DIR/contact-sheet.png with a row per step. One GL context and one
// upload of every mesh (and of the occupancy map) serve the whole run. docs/rendering.md.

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

namespace asr::sim {

// --snapshots: every step as it happens, only the last step at the end, or nothing.
enum class SnapshotMode { All, Final, None };
// "all", "final" or "none"; throws std::invalid_argument listing them otherwise.
SnapshotMode parseSnapshotMode(const std::string& name);
const char* toString(SnapshotMode mode);

// Wall-clock seconds spent so far, for the run report and the speed budget (docs/benchmarks.md).
struct SnapshotTiming {
  int steps = 0;          // steps written
  double render_s = 0;    // drawing, read-back and captions
  double encode_s = 0;    // PNG encoding and writing (contact sheet included)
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
  // buffers here. Throws std::runtime_error if no GL context can be made.
  SnapshotWriter(const Scenario& scenario, const Constellation& constellation,
                 MeshLibrary& meshes, const OccupancyGrid& map, std::string out_dir);

  // The four captioned pictures of a step, without writing anything. Overviews are framed by
  // render.overview_framing ("step": stepOverviewView; "room": overviewView() as it is).
  StepImages renderStep(const StepRecord& step);

  // Renders the step, writes its four PNGs and its caption file (creating DIR/snapshots) and
  // keeps a contact-sheet row. Returns the paths written: overview, top, left, right, caption.
  std::vector<std::string> writeStep(const StepRecord& step);

  // Writes DIR/contact-sheet.png from the steps written so far and returns its path. Throws
  // std::logic_error if no step was written.
  std::string writeContactSheet();

  const SnapshotTiming& timing() const { return timing_; }
  const OverviewView& overviewView() const { return view_; }

 private:
  StepImages renderPictures(const StepRecord& step);  // without captions
  void addCaptions(StepImages& images, const StepRecord& step) const;

  StepScene scene_;
  Renderer renderer_;
  SceneMeshes meshes_;
  TopView top_;
  OverviewView view_;
  int camera_width_;
  int camera_height_;
  std::string out_dir_;
  ContactSheet sheet_;
  SnapshotTiming timing_;
};

// Name of a step's picture: "step-07-overview.png" (two digits, more when needed).
std::string snapshotFileName(int step, const std::string& kind);
// Name of a step's caption file: "step-07-caption.txt".
std::string snapshotCaptionFileName(int step);

// Caption lines as plain text, one per line (swatches dropped).
std::string captionText(const std::vector<TextLine>& lines);

}  // namespace asr::sim
