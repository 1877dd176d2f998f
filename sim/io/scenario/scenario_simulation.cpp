// The `simulation:` section (docs/scenario-format.md, "Simulation"; docs/simulator.md): time
// step, navigation, detection and laser settings of the simulated robot. Read for their form
// only; SimulationParams::validate() checks the values.
#include <algorithm>
#include <limits>

#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/parameter_yaml.h"

namespace asr::sim::scenario_io {
namespace {

constexpr int kAnyInt = std::numeric_limits<int>::min();

const std::vector<std::string> kFrustumModes = {"both", "either", "left", "right"};

void readNavigation(Context& ctx, const YamlField& field, NavigationParams& p) {
  MapReader m(ctx.reader, field,
              {"grid_resolution", "clearance", "goal_tolerance", "goal_heading_tolerance",
               "position_noise", "heading_noise", "max_drive_time", "max_planner_expansions"});
  p.grid_resolution_m = m.number("grid_resolution", p.grid_resolution_m);
  p.clearance_m = m.number("clearance", p.clearance_m);
  p.goal_tolerance_m = m.number("goal_tolerance", p.goal_tolerance_m);
  p.goal_tolerance_rad = m.degrees("goal_heading_tolerance", p.goal_tolerance_rad);
  p.position_noise_m = m.number("position_noise", p.position_noise_m);
  p.heading_noise_rad = m.degrees("heading_noise", p.heading_noise_rad);
  p.max_drive_time_s = m.number("max_drive_time", p.max_drive_time_s);
  p.max_planner_expansions =
      m.integer("max_planner_expansions", p.max_planner_expansions, kAnyInt, "an integer");
}

void readDetection(Context& ctx, const YamlField& field, DetectionSimParams& p) {
  MapReader m(ctx.reader, field,
              {"frustum_mode", "startup_time", "favourable_angle", "min_inside_fraction",
               "occlusion_points", "min_visible_fraction", "position_noise", "orientation_noise",
               "false_negative_rate", "false_positive_rate"});
  if (const auto f = m.get("frustum_mode")) {
    if (const auto mode = ctx.reader.string(*f)) {
      if (std::find(kFrustumModes.begin(), kFrustumModes.end(), *mode) != kFrustumModes.end())
        p.frustum_mode = parseStereoMode(*mode);
      else
        ctx.reader.error(
            *f, "unknown frustum mode '" + *mode + "'" + didYouMean(*mode, kFrustumModes, true));
    }
  }
  p.startup_s = m.number("startup_time", p.startup_s);
  p.favourable_angle_rad = m.degrees("favourable_angle", p.favourable_angle_rad);
  p.min_inside_fraction = m.number("min_inside_fraction", p.min_inside_fraction);
  p.occlusion_points = m.integer("occlusion_points", p.occlusion_points, kAnyInt, "an integer");
  p.min_visible_fraction = m.number("min_visible_fraction", p.min_visible_fraction);
  p.position_noise_m = m.number("position_noise", p.position_noise_m);
  p.orientation_noise_rad = m.degrees("orientation_noise", p.orientation_noise_rad);
  p.false_negative_rate = m.number("false_negative_rate", p.false_negative_rate);
  p.false_positive_rate = m.number("false_positive_rate", p.false_positive_rate);
}

void readLaser(Context& ctx, const YamlField& field, LaserParams& p) {
  MapReader m(ctx.reader, field, {"height", "fov", "beams", "max_range"});
  p.height_m = m.number("height", p.height_m);
  p.fov_rad = m.degrees("fov", p.fov_rad);
  p.beams = m.integer("beams", p.beams, kAnyInt, "an integer");
  p.max_range_m = m.number("max_range", p.max_range_m);
}

}  // namespace

SimulationParams readSimulation(Context& ctx, const YamlField& field) {
  SimulationParams p;
  MapReader m(ctx.reader, field, {"time_step", "navigation", "detection", "laser"});
  p.time_step_s = m.number("time_step", p.time_step_s);
  if (const auto f = m.get("navigation")) readNavigation(ctx, *f, p.navigation);
  if (const auto f = m.get("detection")) readDetection(ctx, *f, p.detection);
  if (const auto f = m.get("laser")) readLaser(ctx, *f, p.laser);
  reportParameterErrors(ctx.reader, field, p.validate());
  return p;
}

}  // namespace asr::sim::scenario_io
