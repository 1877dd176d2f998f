#pragma once
// What camera views see of the furniture's support surfaces (docs/asr-loop.md, "Uninformed
// search", steps 1-3), planned from the map alone: the targets (a point on a support surface,
// seen from one of its four sides, since objects may face any way) and, for every candidate view
// (a free base position of a grid, a heading, a PTU view of a tessellated sphere), the targets it
// covers. The uninformed tour chooses whole stops from these views; ASR's direct search chooses
// single views among what no view has covered yet.

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/asr/uninformed_search_params.h"
#include "core/geometry/occupancy_grid.h"
#include "core/robot/kinematics.h"
#include "core/world/furniture_geometry.h"
#include "core/world/known_world.h"

namespace asr {

struct PanTilt {
  double pan = 0, tilt = 0;  // rad
};

// The PTU views of step 1, chained by nearest neighbour in (pan, tilt) from the one with the
// smallest pan (ties: smallest tilt). Throws std::invalid_argument for a non-positive spacing.
std::vector<PanTilt> tessellatedViews(const PanTiltUnit& ptu, double spacing);

// The targets of a world: target t is sample t / 4 seen from side t % 4 (0: +x, 1: +y, 2: -x,
// 3: -y of its surface's axes).
struct SurfaceTargets {
  std::vector<Eigen::Vector3d> samples_W;  // `sample_height` above every support surface
  std::vector<double> surface_yaw;         // per sample: its surface's x axis, rad
  std::vector<SolidPart> solids;           // the static parts that hide samples
  double object_radius = 0;                // m, the ball a view must hold around a sample
  int count() const { return 4 * static_cast<int>(samples_W.size()); }
};

SurfaceTargets surfaceTargets(const World& world, const UninformedSearchParams& params);

// The targets a stereo pair sees (ascending): samples whose ball lies in both cameras' frustums,
// not hidden by a solid part from the pivot, each from the side the pivot looks from.
std::vector<int> targetsSeenBy(const SurfaceTargets& targets, const CameraPoses& cameras,
                               const FrustumParams& frustum);

// The share of the support-surface samples that at least one of `views` (stereo pairs) sees from
// some side, by targetsSeenBy: how much of the surfaces a run looked at (run.json
// `surfaces_seen`). Nothing for a world without support surfaces.
std::optional<double> seenSampleFraction(const SurfaceTargets& targets,
                                         const std::vector<CameraPoses>& views,
                                         const FrustumParams& frustum);

// One candidate view and the targets it covers (ascending, never empty).
struct CandidateView {
  Eigen::Vector2d position_W = Eigen::Vector2d::Zero();  // base, m
  double heading = 0;                                    // base, rad (wrapped into (-pi, pi])
  PanTilt view;
  std::vector<int> targets;
};

struct CandidateViews {
  int sphere_views = 0;  // views of the tessellated sphere within the PTU limits
  int positions = 0;     // free grid positions connected to the start
  // Every view that covers a target, by grid position (row by row), then heading, then view in
  // tessellatedViews order. Candidates see from the pivot at tilt 0 of their position.
  std::vector<CandidateView> views;
};

// Steps 1-3 for the scenario's robot on `floor` (the map the robot reports, not inflated), with
// positions connected to start_W (m). Throws std::invalid_argument for invalid parameters.
CandidateViews candidateViews(const KnownWorld& world, const OccupancyGrid& floor,
                              const Eigen::Vector2d& start_W, const SurfaceTargets& targets,
                              const UninformedSearchParams& params);

}  // namespace asr
