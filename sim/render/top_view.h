#pragma once
// The top view of one NBV step (docs/rendering.md; paper Figs. 4 and 5): the occupancy map (free,
// occupied, and free cells too close to an obstacle for the robot's base), the true objects,
// the predicted poses as dots, the robot's path so far, the hexagon-grid positions of every
// iteration of Algorithm 1 in its own colour, each iteration's best position with its view
// direction, and the footprints of the current (red) and NBV (blue) view pairs.

#include <optional>

#include <Eigen/Geometry>

#include "core/asr/step_record.h"
#include "core/geometry/occupancy_grid.h"
#include "sim/render/image.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_meshes.h"
#include "sim/render/step_scene.h"
#include "sim/render/text_overlay.h"

namespace asr::sim {

class TopView {
 public:
  // Uploads the map to `renderer` once, coloured by cell state; cells within `robot_radius`
  // (m) of an occupied cell show as "too close" (the map the NBV search inflates).
  TopView(Renderer& renderer, const OccupancyGrid& map, double robot_radius);

  // Renders the step at frame_width x frame_height (at most the renderer's size), looking
  // straight down at the room and the map, or at `region` (x, y in m) when given (a close-up of
  // one NBV iteration, paper Fig. 5); world +x points right, +y up. No caption; the metric
  // grid's labels (of cap height `label_font_px`, markLabelFontPx for a step picture) kept
  // apart from the pixels, for a canvas to draw as text (withLabels draws them in). Step
  // snapshots draw it without MSAA (a third of the cost; flat map colours need little
  // smoothing), the paper's figures with it.
  LabelledImage render(Renderer& renderer, SceneMeshes& meshes, const StepScene& scene,
                       const StepRecord& step, int frame_width, int frame_height,
                       const std::optional<Eigen::AlignedBox2d>& region, Antialiasing antialiasing,
                       int label_font_px) const;

  // Metres shown across the frame's width for a frame of this aspect (width / height).
  double widthShown(const Scenario& scenario, double aspect) const;

 private:
  std::optional<MeshId> map_mesh_;  // none for an empty map
  Eigen::AlignedBox2d map_extent_;
};

// Radius (m) of the dots that mark the positions of an iteration with this hexagon radius (m),
// in a top view of `metres_per_px` (0: no minimum in pixels).
double sampleDotRadius(double hex_radius, double metres_per_px = 0.0);

}  // namespace asr::sim
