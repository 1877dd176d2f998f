#include "core/scenario/simulation_parameters.h"

namespace asr {

ParameterErrors SimulationParams::validate() const {
  ParameterCheck c;
  c.inRange("time_step", time_step_s, 0.0, 1.0, true, false);

  const NavigationParams& n = navigation;
  c.inRange("navigation.grid_resolution", n.grid_resolution_m, 0.0, 0.5, true, false);
  c.nonNegative("navigation.clearance", n.clearance_m);
  c.positive("navigation.goal_tolerance", n.goal_tolerance_m);
  c.degreesInRange("navigation.goal_heading_tolerance", n.goal_tolerance_rad, 0, 180, true, false);
  c.nonNegative("navigation.position_noise", n.position_noise_m);
  c.nonNegative("navigation.heading_noise", n.heading_noise_rad);
  c.positive("navigation.max_drive_time", n.max_drive_time_s);
  c.positiveCount("navigation.max_planner_expansions", n.max_planner_expansions);

  const DetectionSimParams& d = detection;
  c.nonNegative("detection.startup_time", d.startup_s);
  c.degreesInRange("detection.favourable_angle", d.favourable_angle_rad, 0, 180, true, false);
  c.inRange("detection.min_inside_fraction", d.min_inside_fraction, 0, 1, true, false);
  c.positiveCount("detection.occlusion_points", d.occlusion_points);
  c.unitInterval("detection.min_visible_fraction", d.min_visible_fraction);
  c.nonNegative("detection.position_noise", d.position_noise_m);
  c.nonNegative("detection.orientation_noise", d.orientation_noise_rad);
  c.unitInterval("detection.false_negative_rate", d.false_negative_rate);
  c.unitInterval("detection.false_positive_rate", d.false_positive_rate);

  const LaserParams& l = laser;
  c.nonNegative("laser.height", l.height_m);
  c.degreesInRange("laser.fov", l.fov_rad, 0, 360, true, false);
  c.positiveCount("laser.beams", l.beams);
  c.positive("laser.max_range", l.max_range_m);
  return std::move(c).errors();
}

}  // namespace asr
