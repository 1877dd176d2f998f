// The `parameters:` section (docs/scenario-format.md, "Parameters"). Each part is read into its
// component's struct, checking only the form of the values; the struct's validate() then checks
// them, the same check `asr run` relies on, reported at the keys.
#include <algorithm>
#include <limits>

#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/parameter_yaml.h"

namespace asr::sim::scenario_io {
namespace {

constexpr int kAnyInt = std::numeric_limits<int>::min();

// A name among `names`, parsed; an unknown one is reported with a did-you-mean and the choices.
template <typename E>
void readName(Context& ctx, MapReader& m, const std::string& key, const std::string& what,
              const std::vector<std::string>& names, E (*parse)(const std::string&), E& value) {
  const auto f = m.get(key);
  if (!f) return;
  const auto name = ctx.reader.string(*f);
  if (!name) return;
  if (std::find(names.begin(), names.end(), *name) != names.end())
    value = parse(*name);
  else
    ctx.reader.error(*f, "unknown " + what + " '" + *name + "'" + didYouMean(*name, names, true));
}

void readRecognition(Context& ctx, const YamlField& field, ism::RecognitionParams& p) {
  MapReader m(ctx.reader, field, {"sensitivity", "max_orientation_deviation", "rater"});
  p.sensitivity = m.number("sensitivity", p.sensitivity);
  p.max_angle_deviation = m.degrees("max_orientation_deviation", p.max_angle_deviation);
  readName(ctx, m, "rater", "rater", {"simple", "apo"}, &ism::parseRaterType, p.rater);
  reportParameterErrors(ctx.reader, field, p.validate());
}

void readNbv(Context& ctx, const YamlField& field, nbv::NbvSettings& p) {
  readNbvSettings(ctx.reader, field, NbvKeys::Scenario, p);
  reportParameterErrors(ctx.reader, field, p.validate());
}

void readStateMachine(Context& ctx, const YamlField& field, StateMachineParameters& p) {
  MapReader m(ctx.reader, field,
              {"min_utility_for_moving",
               "too_many_deactivated_ratio",
               "required_scene_confidence",
               "max_views",
               "time_limit",
               "filter_viewports",
               "viewport_distance",
               "viewport_angle",
               "remaining_attempts",
               "instance_selection",
               "importance_resampled_size",
               "prediction_generation_factor",
               "aim_views",
               "direct_search",
               "direct_search_radius",
               "prediction_orientation_error",
               "widening_steps",
               "place_on_support",
               "support_distance",
               "occlusion_by_found_objects"});
  p.min_utility_for_moving = m.number("min_utility_for_moving", p.min_utility_for_moving);
  p.too_many_deactivated_ratio =
      m.number("too_many_deactivated_ratio", p.too_many_deactivated_ratio);
  p.required_scene_confidence = m.number("required_scene_confidence", p.required_scene_confidence);
  p.max_views = m.integer("max_views", p.max_views, kAnyInt, "an integer");
  p.time_limit_s = m.number("time_limit", p.time_limit_s);
  p.filter_viewports = m.boolean("filter_viewports", p.filter_viewports);
  p.viewport_distance = m.number("viewport_distance", p.viewport_distance);
  p.viewport_angle = m.degrees("viewport_angle", p.viewport_angle);
  p.remaining_attempts =
      m.integer("remaining_attempts", p.remaining_attempts, kAnyInt, "an integer");
  readName(ctx, m, "instance_selection", "instance selection", {"greedy", "resampling"},
           &parseInstanceSelection, p.instance_selection);
  p.importance_resampled_size =
      m.integer("importance_resampled_size", p.importance_resampled_size, kAnyInt, "an integer");
  p.prediction_generation_factor =
      m.number("prediction_generation_factor", p.prediction_generation_factor);
  p.aim_views = m.boolean("aim_views", p.aim_views);
  p.direct_search = m.boolean("direct_search", p.direct_search);
  p.direct_search_radius = m.number("direct_search_radius", p.direct_search_radius);
  p.prediction_orientation_error =
      m.degrees("prediction_orientation_error", p.prediction_orientation_error);
  p.widening_steps = m.integer("widening_steps", p.widening_steps, kAnyInt, "an integer");
  p.place_on_support = m.boolean("place_on_support", p.place_on_support);
  p.support_distance = m.number("support_distance", p.support_distance);
  p.occlusion_by_found_objects =
      m.boolean("occlusion_by_found_objects", p.occlusion_by_found_objects);
  reportParameterErrors(ctx.reader, field, p.validate());
}

void readRender(Context& ctx, const YamlField& field, RenderParams& p) {
  MapReader m(ctx.reader, field,
              {"width", "height", "overview_eye", "overview_target", "overview_fovy",
               "camera_width", "overview_framing"});
  p.width = m.integer("width", p.width, kAnyInt, "an integer");
  p.height = m.integer("height", p.height, kAnyInt, "an integer");
  p.camera_width = m.integer("camera_width", p.camera_width, kAnyInt, "an integer");
  if (const auto f = m.get("overview_eye")) {
    if (const auto v = ctx.reader.numbers(*f, {3})) p.overview_eye = Eigen::Vector3d(*v);
  }
  if (const auto f = m.get("overview_target")) {
    if (const auto v = ctx.reader.numbers(*f, {3})) p.overview_target = Eigen::Vector3d(*v);
  }
  p.overview_fovy = m.degrees("overview_fovy", p.overview_fovy);
  readName(ctx, m, "overview_framing", "framing", {"step", "room"}, &parseOverviewFraming,
           p.overview_framing);
  reportParameterErrors(ctx.reader, field, p.validate());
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
