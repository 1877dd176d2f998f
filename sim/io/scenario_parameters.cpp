#include "sim/io/scenario_sections.h"

namespace asr::sim::scenario_io {
namespace {

const std::vector<std::string> kRaters = {"simple", "apo"};
const std::vector<std::string> kInstanceSelections = {"greedy", "resampling"};
const std::vector<std::string> kOverviewFramings = {"step", "room"};

void readRecognition(Context& ctx, const YamlField& field, RecognitionParams& p) {
  MapReader m(ctx.reader, field, {"sensitivity", "max_orientation_deviation", "rater"});
  p.sensitivity = m.number("sensitivity", p.sensitivity, NumberRange::positive());
  p.max_orientation_deviation = m.degrees("max_orientation_deviation",
                                          p.max_orientation_deviation,
                                          NumberRange::leftOpen(0.0, 180.0));
  if (const auto f = m.get("rater")) {
    if (const auto rater = ctx.reader.string(*f)) {
      if (std::find(kRaters.begin(), kRaters.end(), *rater) != kRaters.end())
        p.rater = *rater;
      else
        ctx.reader.error(*f, "unknown rater '" + *rater + "'" + didYouMean(*rater, kRaters, true));
    }
  }
}

void readNbv(Context& ctx, const YamlField& field, NbvParams& p) {
  MapReader m(ctx.reader, field,
              {"sphere_samples", "hex_radius", "epsilon", "max_iterations",
               "normal_angle_threshold", "update_angle_threshold", "omega_utility", "omega_pan",
               "omega_tilt", "omega_rotation", "omega_base", "omega_recognition", "sigma_base",
               "clearance"});
  const NumberRange positive = NumberRange::positive();
  const NumberRange weight = NumberRange::nonNegative();
  const NumberRange angle = NumberRange::leftOpen(0.0, 180.0);
  p.sphere_samples = m.integer("sphere_samples", p.sphere_samples, 1, "a positive integer");
  p.hex_radius = m.number("hex_radius", p.hex_radius, positive);
  p.epsilon = m.number("epsilon", p.epsilon, positive);
  p.max_iterations = m.integer("max_iterations", p.max_iterations, 1, "a positive integer");
  p.normal_angle_threshold = m.degrees("normal_angle_threshold", p.normal_angle_threshold, angle);
  p.update_angle_threshold = m.degrees("update_angle_threshold", p.update_angle_threshold, angle);
  p.omega_utility = m.number("omega_utility", p.omega_utility, weight);
  p.omega_pan = m.number("omega_pan", p.omega_pan, weight);
  p.omega_tilt = m.number("omega_tilt", p.omega_tilt, weight);
  p.omega_rotation = m.number("omega_rotation", p.omega_rotation, weight);
  p.omega_base = m.number("omega_base", p.omega_base, weight);
  p.omega_recognition = m.number("omega_recognition", p.omega_recognition, weight);
  p.sigma_base = m.number("sigma_base", p.sigma_base, positive);
  p.clearance = m.number("clearance", p.clearance, NumberRange::nonNegative());
}

void readStateMachine(Context& ctx, const YamlField& field, StateMachineParams& p) {
  MapReader m(ctx.reader, field,
              {"min_utility_for_moving", "too_many_deactivated_ratio", "required_scene_confidence",
               "max_views", "time_limit", "filter_viewports", "viewport_distance",
               "viewport_angle", "remaining_attempts", "instance_selection",
               "importance_resampled_size", "prediction_generation_factor", "aim_views"});
  const NumberRange unit = NumberRange::unitInterval();
  p.min_utility_for_moving = m.number("min_utility_for_moving", p.min_utility_for_moving, unit);
  p.too_many_deactivated_ratio =
      m.number("too_many_deactivated_ratio", p.too_many_deactivated_ratio, unit);
  p.required_scene_confidence =
      m.number("required_scene_confidence", p.required_scene_confidence, unit);
  p.max_views = m.integer("max_views", p.max_views, 1, "a positive integer");
  p.time_limit_s = m.number("time_limit", p.time_limit_s, NumberRange::positive());
  p.filter_viewports = m.boolean("filter_viewports", p.filter_viewports);
  p.viewport_distance =
      m.number("viewport_distance", p.viewport_distance, NumberRange::nonNegative());
  p.viewport_angle =
      m.degrees("viewport_angle", p.viewport_angle, NumberRange::closed(0.0, 180.0));
  p.remaining_attempts =
      m.integer("remaining_attempts", p.remaining_attempts, 1, "a positive integer");
  if (const auto f = m.get("instance_selection")) {
    if (const auto sel = ctx.reader.string(*f)) {
      if (std::find(kInstanceSelections.begin(), kInstanceSelections.end(), *sel) !=
          kInstanceSelections.end())
        p.instance_selection = *sel;
      else
        ctx.reader.error(*f, "unknown instance selection '" + *sel + "'" +
                                 didYouMean(*sel, kInstanceSelections, true));
    }
  }
  p.importance_resampled_size = m.integer("importance_resampled_size",
                                          p.importance_resampled_size, 1, "a positive integer");
  p.prediction_generation_factor = m.number("prediction_generation_factor",
                                            p.prediction_generation_factor,
                                            NumberRange::positive());
  p.aim_views = m.boolean("aim_views", p.aim_views);
}

void readRender(Context& ctx, const YamlField& field, RenderParams& p) {
  MapReader m(ctx.reader, field,
              {"width", "height", "overview_eye", "overview_target", "overview_fovy",
               "camera_width", "overview_framing"});
  p.width = m.integer("width", p.width, 1, "a positive integer");
  p.height = m.integer("height", p.height, 1, "a positive integer");
  p.camera_width = m.integer("camera_width", p.camera_width, 1, "a positive integer");
  if (const auto f = m.get("overview_eye")) {
    if (const auto v = ctx.reader.numbers(*f, {3})) p.overview_eye = Eigen::Vector3d(*v);
  }
  if (const auto f = m.get("overview_target")) {
    if (const auto v = ctx.reader.numbers(*f, {3})) p.overview_target = Eigen::Vector3d(*v);
  }
  if (p.overview_eye && p.overview_target && *p.overview_eye == *p.overview_target)
    ctx.reader.error(*m.get("overview_target"), "must differ from overview_eye");
  p.overview_fovy = m.degrees("overview_fovy", p.overview_fovy, NumberRange::open(0.0, 180.0));
  if (const auto f = m.get("overview_framing")) {
    if (const auto framing = ctx.reader.string(*f)) {
      if (std::find(kOverviewFramings.begin(), kOverviewFramings.end(), *framing) !=
          kOverviewFramings.end())
        p.overview_framing = *framing;
      else
        ctx.reader.error(*f, "unknown framing '" + *framing + "'" +
                                 didYouMean(*framing, kOverviewFramings, true));
    }
  }
}

}  // namespace

Parameters readParameters(Context& ctx, const YamlField& field) {
  Parameters p;
  MapReader m(ctx.reader, field, {"seed", "recognition", "nbv", "state_machine", "render"});
  if (const auto f = m.get("seed")) p.seed = ctx.reader.unsignedInteger(*f).value_or(p.seed);
  if (const auto f = m.get("recognition")) readRecognition(ctx, *f, p.recognition);
  if (const auto f = m.get("nbv")) readNbv(ctx, *f, p.nbv);
  if (const auto f = m.get("state_machine")) readStateMachine(ctx, *f, p.state_machine);
  if (const auto f = m.get("render")) readRender(ctx, *f, p.render);
  return p;
}

}  // namespace asr::sim::scenario_io
