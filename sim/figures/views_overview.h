#pragma once
// The views of a whole run in one picture (paper Figs. 8 and 9.3-4): the world, the recognised
// scenes as relation lines, the robot's start as a red arrow on the floor, and every view the
// robot reached as an arrow from its camera pivot along the view direction, standing on a thin
// pillar over its base position (a dot on the floor), optionally with its camera's frustum. Views
// taken from one base position form a cluster (the uninformed search's sphere of views at each of
// its positions).

#include <vector>

#include <Eigen/Core>

#include "core/asr/step_record.h"
#include "sim/render/image.h"
#include "sim/render/overview.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_meshes.h"
#include "sim/render/step_scene.h"

namespace asr::sim {

struct ViewsPicture {
  RobotConfiguration start;
  std::vector<RobotConfiguration> views;  // reached
  Rgba view_color;
  bool frustums = false;              // also each view's left camera frustum (few views)
  std::vector<SceneSnapshot> scenes;  // drawn as relation lines
};

// `base` gives the viewing direction and field of view; the camera moves as close as fits the
// objects, the start and every view (fittedView, overview.h).
Image renderViewsOverview(Renderer& renderer, SceneMeshes& meshes, const StepScene& scene,
                          const ViewsPicture& picture, const OverviewView& base, int width,
                          int height);

}  // namespace asr::sim
