#pragma once
// The tour of the uninformed search (paper Sec. I footnote 1, Sec. VII-D footnote 15): robot
// positions on a grid, reduced to a few promising points and each with the robot turned towards
// the furniture, plus the camera views every stop turns through. Planned from the map alone (the
// free floor, the furniture's support surfaces and solid parts), never from object poses.
//
// The rule (docs/asr-loop.md, "Uninformed search"):
//  1. Views: the directions of a geodesic sphere (core/geometry/geodesic_sphere.h) with
//     neighbours at most `view_spacing` apart, kept where pan and tilt lie within the PTU limits.
//     A stop turns through those of them that see one of its targets (below), so no view looks
//     at the ceiling or a bare wall.
//  2. Candidates: the centres of a `grid_spacing` grid over the room whose cell is free in the
//     floor map inflated by robot radius + `clearance` and connected to the start, each with the
//     headings k * `heading_step`.
//  3. Targets: every surface sample (support_surfaces.h) seen from each of its four sides (the
//     quadrants of the surface's axes), since objects may face any way. A candidate covers a
//     target when one of its views holds a ball of `object_radius` around the sample in both
//     frustums, no wall or furniture part lies between camera and sample, and the camera is on
//     that side.
//  4. Promising points: greedy set cover - repeatedly the candidate covering most targets not
//     covered yet (ties: grid order, then heading order) while it adds at least
//     `min_new_targets`.
//  5. Order: nearest neighbour (Euclidean, as the original's RecordingManager) from the start.

#include <vector>

#include <Eigen/Core>

#include "core/asr/surface_coverage.h"
#include "core/asr/uninformed_search_params.h"
#include "core/geometry/occupancy_grid.h"
#include "core/world/known_world.h"

namespace asr {

struct TourStop {
  double x = 0, y = 0, heading = 0;  // m, m, rad (wrapped into (-pi, pi])
  std::vector<PanTilt> views;        // turned through here, in this order
  int new_targets = 0;               // targets it covered first (why the set cover chose it)
};

struct UninformedTour {
  int sphere_views = 0;         // views of the tessellated sphere within the PTU limits
  std::vector<TourStop> stops;  // in visiting order
  int surface_samples = 0;      // samples on all support surfaces
  int covered_samples = 0;      // of those, seen from some stop
  int covered_targets = 0;      // (sample, side) pairs seen from some stop
  int candidates = 0;           // free, connected grid positions considered
};

// The whole tour for the known world and robot on `floor` (the map the robot reports, not
// inflated), starting from start_W (m). Throws std::invalid_argument for invalid parameters.
UninformedTour planUninformedTour(const KnownWorld& world, const OccupancyGrid& floor,
                                  const Eigen::Vector2d& start_W,
                                  const UninformedSearchParams& params);

}  // namespace asr
