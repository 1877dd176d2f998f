#pragma once
// The settings of the uninformed tour's planning (core/asr/uninformed_tour.h), which ASR's direct
// search (core/asr/direct_search.h) plans from as well. Metres and radians.

#include <cmath>
#include <optional>

#include "core/common/parameter_check.h"

namespace asr {

struct UninformedSearchParams {
  double grid_spacing = 0.25;               // m, spacing of candidate base positions
  double clearance = 0.1;                   // m, kept free beyond the robot radius
  double heading_step = 15.0 * M_PI / 180;  // rad, candidate base headings
  std::optional<double> view_spacing;       // rad; default min(fovx, fovy) / 2
  double surface_sample_spacing = 0.25;     // m, grid of points on every support surface
  double sample_height = 0.05;              // m, the points' height above the surface
  double object_radius = 0.1;               // m, ball around a sample a view must hold
  int min_new_targets = 3;                  // a stop must add this many targets
  int max_views = 1000;                     // detections before the run stops (ViewLimit)

  // Every bad field (non-positive or non-finite) under its name; empty when valid.
  ParameterErrors validate() const;
};

}  // namespace asr
