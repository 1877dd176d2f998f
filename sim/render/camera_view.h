#pragma once
// What one of the robot's cameras sees: the world (full-height walls) rendered from the camera
// pose with the camera's frustum (field of view; near and far clipping at ncp and fcp, so what
// is drawn is what the detector can see), and this step's detections as cyan boxes.

#include <vector>

#include "core/episode/robot_interface.h"
#include "core/geometry/frustum.h"
#include "sim/render/image.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_meshes.h"
#include "sim/render/step_scene.h"

namespace asr::sim {

// Image height for a camera image `width` pixels wide whose aspect matches the frustum's
// fields of view (tan(fovx/2) / tan(fovy/2)); at least 1.
int cameraImageHeight(const FrustumParams& frustum, int width);

// Renders the view of the camera at X_WC (project convention: x view axis, y left, z up) at
// frame_width x frame_height (at most the renderer's size), `detections` (objects of
// `catalogue`) boxed.
Image renderCameraView(Renderer& renderer, SceneMeshes& meshes, const StepScene& scene,
                       const Pose3& X_WC, const IdentityCatalogue& catalogue,
                       const std::vector<Detection>& detections, int frame_width, int frame_height);

}  // namespace asr::sim
