#pragma once
// Panel 2 of the paper's Fig. 4: the camera orientation set of Algorithm 1 (the golden-angle
// spiral within the PTU's tilt limits, core/nbv/candidate_sampling.h) as points on a sphere
// around the camera pivot at the first iteration's best robot position, each coloured by the
// reward NBV estimation gives that view, and the chosen orientation as an arrow.

#include <vector>

#include <Eigen/Core>

#include "core/asr/step_record.h"
#include "core/geometry/occupancy_grid.h"
#include "core/nbv/nbv_estimator.h"
#include "sim/render/image.h"
#include "sim/render/overview.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_meshes.h"
#include "sim/render/step_scene.h"
#include "sim/render/text_overlay.h"

namespace asr::sim {

// The NBV problem the step was estimated on, rebuilt from its record: its predicted poses (all
// of their types targets), the configuration before, the run's NBV parameters and `map`.
nbv::NbvProblem stepProblem(const StepRecord& step, const OccupancyGrid& map);

struct RatedOrientation {
  Eigen::Vector3d axis;  // unit view direction
  double reward = 0;
  double utility = 0;
};

// Every reachable orientation of the problem's sphere samples at floor position xy, rated with
// nbv::rateView against the normaliser `u_max` of the iteration it belongs to. rateView splits
// the azimuth into heading and pan from the current heading, the estimator by its own rule, so
// rewards can differ from the estimator's by a few per cent.
std::vector<RatedOrientation> rateOrientations(const nbv::NbvProblem& problem,
                                               const Eigen::Vector2d& xy, double u_max);

// The sphere (radius 0.45 m) around the pivot of `best` with `rated` on it, the robot at
// `best`'s configuration, the world and the step's predicted poses, seen from the overview's
// direction, with the colour scale of the rewards (a bar from 0 to the best, and the grey of
// orientations without utility) at the right, its labels of cap height `label_font_px` kept
// apart. Throws std::invalid_argument if the step has no NBV iteration.
LabelledImage renderOrientationSphere(Renderer& renderer, SceneMeshes& meshes,
                                      const StepScene& scene, const StepRecord& step,
                                      const std::vector<RatedOrientation>& rated,
                                      const OverviewView& base, int width, int height,
                                      int label_font_px);

}  // namespace asr::sim
