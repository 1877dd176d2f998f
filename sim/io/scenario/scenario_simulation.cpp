// The `simulation:` section (docs/scenario-format.md, "Simulation"; docs/simulator.md): time
// step, navigation, detection and laser settings of the simulated robot. Read for their form
// only; SimulationParams::validate() checks the values.
#include "core/scenario/detection_profile.h"
#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/parameter_yaml.h"
#include "sim/io/yaml/yaml_fields.h"

namespace asr::sim::scenario_io {
namespace {

using Nav = NavigationParams;
using Det = DetectionSimParams;

const FieldTable<Nav> kNavigation = {
    numberField("grid_resolution", &Nav::grid_resolution_m),
    numberField("clearance", &Nav::clearance_m),
    numberField("goal_tolerance", &Nav::goal_tolerance_m),
    degreesField("goal_heading_tolerance", &Nav::goal_tolerance_rad),
    numberField("position_noise", &Nav::position_noise_m),
    degreesField("heading_noise", &Nav::heading_noise_rad),
    numberField("max_drive_time", &Nav::max_drive_time_s),
    integerField("max_planner_expansions", &Nav::max_planner_expansions)};

// `profile` sets every detection setting to its profile's (docs/simulator.md, "Detection
// profiles"); the keys after it in the table then override what the file gives, so it comes first.
FieldOf<Det> profileField() {
  FieldOf<Det> choice = choiceField("profile", &Det::profile, "detection profile",
                                    detectionProfileNames(), &parseDetectionProfile);
  return {choice.key,
          [read = choice.read](MapReader& m, const std::string& key, Det& d) {
            read(m, key, d);
            d = detectionSettings(d.profile);
          },
          nullptr};
}

const FieldTable<Det> kDetection = {
    profileField(),
    choiceField("frustum_mode", &Det::frustum_mode, "frustum mode",
                {"both", "either", "left", "right"}, &parseStereoMode),
    numberField("startup_time", &Det::startup_s),
    degreesField("favourable_angle", &Det::favourable_angle_rad),
    numberField("min_inside_fraction", &Det::min_inside_fraction),
    integerField("occlusion_points", &Det::occlusion_points),
    numberField("min_visible_fraction", &Det::min_visible_fraction),
    numberField("position_noise", &Det::position_noise_m),
    degreesField("orientation_noise", &Det::orientation_noise_rad),
    numberField("false_negative_rate", &Det::false_negative_rate),
    numberField("false_positive_rate", &Det::false_positive_rate)};

const FieldTable<LaserParams> kLaser = {numberField("height", &LaserParams::height_m),
                                        degreesField("fov", &LaserParams::fov_rad),
                                        integerField("beams", &LaserParams::beams),
                                        numberField("max_range", &LaserParams::max_range_m)};

const FieldTable<SimulationParams> kSimulation = {
    numberField("time_step", &SimulationParams::time_step_s),
    mappingField("navigation", &SimulationParams::navigation, kNavigation),
    mappingField("detection", &SimulationParams::detection, kDetection),
    mappingField("laser", &SimulationParams::laser, kLaser)};

}  // namespace

SimulationParams readSimulation(Context& ctx, const YamlField& field) {
  SimulationParams p;
  MapReader m(ctx.reader, field, fieldKeys(kSimulation));
  readFields(m, kSimulation, p);
  reportParameterErrors(ctx.reader, field, p.validate());
  return p;
}

}  // namespace asr::sim::scenario_io
