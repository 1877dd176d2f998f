#pragma once
// The overview picture of a world: room (walls cut away at knee height so the camera can look
// in), furniture, the true objects of a constellation, the robot at its configuration and the
// frustums of its stereo cameras (paper Fig. 6-9 style).

#include <optional>

#include "core/robot/kinematics.h"
#include "core/scenario/scenario.h"
#include "sim/render/image.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_meshes.h"

namespace asr::sim {

struct OverviewView {
  Eigen::Vector3d eye_W;
  Eigen::Vector3d target_W;
  double fovy = 50.0 * M_PI / 180;  // rad
};

// The scenario's configured overview camera, or one looking at the room from its -y side.
OverviewView defaultOverviewView(const Scenario& scenario);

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

// One complete frame of width x height (within the renderer's size): world, constellation, robot
// at its start, start frustums in red.
Image renderOverview(Renderer& renderer, SceneMeshes& meshes, const Scenario& scenario,
                     const Constellation& constellation, const OverviewView& view, int width,
                     int height);

}  // namespace asr::sim
