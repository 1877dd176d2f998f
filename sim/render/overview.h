#pragma once
// The overview picture of a world: room (walls cut away at knee height so the camera can look
// in), furniture, the true objects of a constellation, the robot at its configuration and the
// frustums of its stereo cameras (paper Fig. 6-9 style).

#include <optional>
#include <vector>

#include "core/robot/kinematics.h"
#include "core/scenario/scenario.h"
#include "sim/render/image.h"
#include "sim/render/overview_labels.h"
#include "sim/render/render_camera.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_meshes.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {

struct OverviewView {
  Eigen::Vector3d eye_W;
  Eigen::Vector3d target_W;
  double fovy = 50.0 * M_PI / 180;  // rad
};

// The scenario's configured overview camera, or one looking at the room from its -y side.
OverviewView defaultOverviewView(const Scenario& scenario);

// The view along base.eye_W -> base.target_W with base's field of view, moved (not turned) until
// `points` fill a width x height frame: `margin_px` from its edges on the axis that binds (left
// and right, or top and bottom), centred on the other axis (a bounding sphere would leave wide
// margins round a flat room). Throws std::invalid_argument for no points or points on one line
// of sight.
OverviewView framedView(const std::vector<Eigen::Vector3d>& points, const OverviewView& base,
                        int width, int height, double margin_px);

// framedView of `points` and of their centre's surroundings to 0.5 m, for a width x height frame
// with a margin of 3 % of its shorter side.
OverviewView fittedView(const std::vector<Eigen::Vector3d>& points, const OverviewView& base,
                        int width, int height);

// The camera a width x height overview frame is drawn with from `view`.
RenderCamera overviewCamera(const Scenario& scenario, const OverviewView& view, int width,
                            int height);

// Every drawn part of a furniture piece, in the world.
Eigen::AlignedBox3d furnitureBounds(const Furniture& furniture, SceneMeshes& meshes);

// Walls are cut this high (m) in pictures from above the room, so the camera sees inside.
inline constexpr double kWallCutHeight = 0.45;

// How high walls are drawn: cut at knee height so a camera above the room looks in, or full
// height (what the robot's cameras see).
enum class Walls { CutAway, Full };

// Draws the static world and the constellation's objects into the current frame.
void drawWorld(Renderer& renderer, SceneMeshes& meshes, const Scenario& scenario,
               const Constellation& constellation, Walls walls = Walls::CutAway);

// Draws the robot at `config` and, if `frustum_color` is set, its two camera frustums.
void drawRobot(Renderer& renderer, SceneMeshes& meshes, const Scenario& scenario,
               const RobotConfiguration& config, const std::optional<Rgba>& frustum_color);

// One frame of width x height (within the renderer's size) from `view`: world, constellation,
// robot at its start, start frustums in red; no labels.
Image renderOverviewScene(Renderer& renderer, SceneMeshes& meshes, const Scenario& scenario,
                          const Constellation& constellation, const OverviewView& view, int width,
                          int height);

// The view overview.png is drawn from: the scenario's overview direction and field of view
// (defaultOverviewView), the camera moved so that the room with its walls, the furniture, the
// robot at its start and the floor's metre marks fill the frame.
OverviewView framedOverviewView(const Scenario& scenario, const Constellation& constellation,
                                SceneMeshes& meshes, int width, int height);

struct OverviewPicture {
  Image scene;        // the render, without labels
  OverviewView view;  // the framed view it was drawn from
  std::vector<PlacedLabel> labels;
};

// overview.png: renderOverviewScene from framedOverviewView, then labelled (overview_labels.h),
// with a title naming the scenario, the constellation, its object count and the robot's start,
// and a legend.
OverviewPicture renderOverview(Renderer& renderer, SceneMeshes& meshes, const Scenario& scenario,
                               const Constellation& constellation, int width, int height);

// The picture on a canvas: the scene embedded, its labels and leader lines drawn as text and
// lines (overview.svg and overview.pdf; its raster is overview.png, drawn on the writer's worker).
VectorCanvas overviewCanvas(const OverviewPicture& picture);

}  // namespace asr::sim
