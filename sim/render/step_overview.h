#pragma once
// The overview picture of one NBV step (docs/rendering.md; paper Figs. 6-9): the world and the
// robot where it estimated the NBV, the current view pair's frustums (red) and the NBV's
// (blue), the predicted poses as shrunk object models (in their type's colour inside the NBV,
// greyed outside) with their active lines of sight (yellow), this step's detections (cyan
// boxes) and each scene's best instance as relation lines from its reference to its matched
// objects, green when every object matched and redder the more are missing (Sec. IV, fn. 2).

#include <optional>

#include "core/asr/step_record.h"
#include "core/geometry/stereo_frustum.h"
#include "sim/render/image.h"
#include "sim/render/overview.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_meshes.h"
#include "sim/render/step_scene.h"

namespace asr::sim {

// Renders the step at frame_width x frame_height (at most the renderer's size) from `view`,
// without caption (see snapshot_captions.h). The objects of `reference`, if given, are drawn
// as translucent blue ghosts: the constellation a shifted or rotated one derives from (paper
// Fig. 9).
Image renderStepOverview(Renderer& renderer, SceneMeshes& meshes, const StepScene& scene,
                         const StepRecord& step, const OverviewView& view, int frame_width,
                         int frame_height, const Constellation* reference = nullptr);

// Each scene's best instance as relation lines from a marker above its reference to its matched
// objects, coloured by the share of objects missing (style::relationColor).
void drawSceneRelations(Renderer& renderer, SceneMeshes& meshes,
                        const std::vector<SceneSnapshot>& scenes);

// Draws the objects of `constellation` translucent in `color` (alpha < 1) into the frame, each
// with its bounding box's edges opaque.
void drawGhostObjects(Renderer& renderer, SceneMeshes& meshes, const Scenario& scenario,
                      const Constellation& constellation, const Rgba& color);

// The view along base.eye_W -> base.target_W (same field of view) moved as close as fits the
// step's content in a width x height frame (fittedView): the robot before and at the NBV, both
// view pairs' frustums, the predicted poses and the detections.
OverviewView stepOverviewView(const StepScene& scene, const StepRecord& step,
                              const OverviewView& base, int width, int height);

// Draws one stereo pair's two frustums: translucent faces and solid edges.
void drawViewPair(Renderer& renderer, const Pose3& X_WL, const Pose3& X_WR,
                  const FrustumParams& frustum, const Rgba& color);

// Wire boxes around detected objects (their drawn bounds grown by `margin` m), as segments.
std::vector<Eigen::Vector3d> detectionBoxes(SceneMeshes& meshes, const IdentityCatalogue& catalogue,
                                            const std::vector<Detection>& detections,
                                            double margin);

// The NBV's stereo frustum (the step's NBV parameters), or nothing when the step has no NBV or it
// found no view.
std::optional<StereoFrustum> nbvStereoFrustum(const StepRecord& step);

}  // namespace asr::sim
