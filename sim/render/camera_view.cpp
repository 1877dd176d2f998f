#include "sim/render/camera_view.h"

#include <algorithm>
#include <cmath>

#include "sim/render/overview.h"
#include "sim/render/snapshot_style.h"
#include "sim/render/step_overview.h"

namespace asr::sim {

int cameraImageHeight(const FrustumParams& f, int width) {
  return std::max(
      1, static_cast<int>(std::lround(width * std::tan(f.fovy / 2) / std::tan(f.fovx / 2))));
}

Image renderCameraView(Renderer& r, SceneMeshes& m, const StepScene& scene, const Pose3& X_WC,
                       const IdentityCatalogue& catalogue, const std::vector<Detection>& detections,
                       int frame_width, int frame_height) {
  const FrustumParams& f = scene.scenario.robot.frustum;
  // The frame's own aspect, so a frame that does not match the frustum is not distorted. One
  // sample per pixel, as a camera's sensor takes: MSAA would cost 2.4x the frame.
  const double aspect = static_cast<double>(frame_width) / frame_height;
  r.beginFrame(RenderCamera::perspective(X_WC, f.fovy, aspect, f.ncp, f.fcp),
               style::kCameraBackground, frame_width, frame_height, Antialiasing::None);
  drawWorld(r, m, scene.scenario, scene.constellation, Walls::Full);
  r.drawLines(detectionBoxes(m, catalogue, detections, 0.02), style::kDetected, 2.0f);
  return r.endFrame();
}

}  // namespace asr::sim
