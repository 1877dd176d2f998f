#pragma once
// The simulator's settings (docs/simulator.md): a scenario's `simulation:` section
// (docs/scenario-format.md, "Simulation"). They describe the simulated world around the robot
// (navigation, the detector's noise, the laser), not the robot's hardware (core/robot) nor an
// algorithm's parameters, so they sit with the scenario, the file model, as plain data.
// Metres, radians, seconds.

#include <cmath>

#include "core/common/parameter_check.h"
#include "core/geometry/stereo_frustum.h"

namespace asr {

struct NavigationParams {
  double grid_resolution_m = 0.05;  // cell edge of the rasterised floor map, m
  double clearance_m = 0.10;        // preferred extra distance to obstacles when planning, m
  double goal_tolerance_m = 0.05;   // the base stops this close to the goal position, m
  double goal_tolerance_rad = 3.0 * M_PI / 180;  // and this close to the goal heading, rad
  double position_noise_m = 0.03;                // std. dev. of the final position per axis, m
  double heading_noise_rad = 2.0 * M_PI / 180;   // std. dev. of the final heading, rad
  double max_drive_time_s = 300;                 // a move that takes longer is aborted, simulated s
  int max_planner_expansions = 1000000;          // A* gives up after expanding this many cells
};

// Named sets of detection settings (core/scenario/detection_profile.h): `ideal`, the defaults
// below; `original`, the original system's simulated recogniser.
enum class DetectionProfile { Ideal, Original };

struct DetectionSimParams {
  // The profile the other settings start from; a scenario's explicit keys may change them.
  DetectionProfile profile = DetectionProfile::Ideal;
  StereoMode frustum_mode = StereoMode::Both;        // which cameras must see an object
  double startup_s = 2.0;                            // fixed cost of one detection request, s
  double favourable_angle_rad = 63.43 * M_PI / 180;  // max angle to a line of sight, rad
  // Share of the 8 corners of an object's box that must lie in a camera's frustum: 0.5, half of
  // them (the paper's "still in the view", measured in docs/simulator.md); 1, every corner (the
  // original's fake recogniser).
  double min_inside_fraction = 0.5;
  int occlusion_points = 9;            // points of an object tested by rays per camera
  double min_visible_fraction = 0.5;   // share of those points that must be unoccluded
  double position_noise_m = 0.0;       // std. dev. of the detected position per axis, m
  double orientation_noise_rad = 0.0;  // std. dev. of the detected rotation per axis, rad
  double false_negative_rate = 0.0;    // chance a visible object is missed, per request
  double false_positive_rate = 0.0;    // chance of a wrong detection, per searched type
};

struct LaserParams {
  double height_m = 0.3;                // scan plane above the floor, m
  double fov_rad = 270.0 * M_PI / 180;  // full opening angle, centred on the heading, rad
  int beams = 541;
  double max_range_m = 10.0;  // m
};

struct SimulationParams {
  double time_step_s = 0.05;  // fixed integration step of the base, s
  NavigationParams navigation;
  DetectionSimParams detection;
  LaserParams laser;

  // Every bad field under its key in the `simulation:` section ("navigation.grid_resolution");
  // empty when valid.
  ParameterErrors validate() const;
};

}  // namespace asr
