// The `parameters:` section (docs/scenario-format.md, "Parameters"). Each part is read into its
// component's struct, checking only the form of the values; the struct's validate() then checks
// them, the same check `asr run` relies on, reported at the keys.
#include <algorithm>

#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/parameter_yaml.h"
#include "sim/io/yaml/yaml_diagnostics.h"
#include "sim/io/yaml/yaml_fields.h"

namespace asr::sim::scenario_io {
namespace {

using ism::RecognitionParams;
using SM = StateMachineParameters;

const FieldTable<RecognitionParams> kRecognition = {
    numberField("sensitivity", &RecognitionParams::sensitivity),
    degreesField("max_orientation_deviation", &RecognitionParams::max_angle_deviation),
    choiceField("rater", &RecognitionParams::rater, "rater", {"simple", "apo"},
                &ism::parseRaterType)};

const FieldTable<SM> kStateMachine = {
    numberField("min_utility_for_moving", &SM::min_utility_for_moving),
    numberField("too_many_deactivated_ratio", &SM::too_many_deactivated_ratio),
    numberField("required_scene_confidence", &SM::required_scene_confidence),
    integerField("max_views", &SM::max_views),
    numberField("time_limit", &SM::time_limit_s),
    booleanField("filter_viewports", &SM::filter_viewports),
    numberField("viewport_distance", &SM::viewport_distance),
    degreesField("viewport_angle", &SM::viewport_angle),
    integerField("remaining_attempts", &SM::remaining_attempts),
    choiceField("instance_selection", &SM::instance_selection, "instance selection",
                {"greedy", "resampling"}, &parseInstanceSelection),
    integerField("importance_resampled_size", &SM::importance_resampled_size),
    numberField("prediction_generation_factor", &SM::prediction_generation_factor),
    booleanField("aim_views", &SM::aim_views),
    integerField("nbv_retries", &SM::nbv_retries),
    choiceField("seen_test", &SM::seen_test, "seen test", {"whole_box", "centre"}, &parseSeenTest),
    choiceField("update_fallback", &SM::update_fallback, "update fallback", {"centres", "nbv"},
                &parseUpdateFallback),
    booleanField("direct_search", &SM::direct_search),
    numberField("direct_search_radius", &SM::direct_search_radius),
    degreesField("prediction_orientation_error", &SM::prediction_orientation_error),
    integerField("widening_steps", &SM::widening_steps),
    booleanField("place_on_support", &SM::place_on_support),
    numberField("support_distance", &SM::support_distance),
    booleanField("occlusion_by_found_objects", &SM::occlusion_by_found_objects),
    numberField("absence_probability", &SM::absence_probability),
    numberField("presence_prior", &SM::presence_prior),
    numberField("look_miss_probability", &SM::look_miss_probability),
    numberField("unmatched_likelihood", &SM::unmatched_likelihood),
    numberField("demonstration_weight", &SM::demonstration_weight),
    numberField("demonstration_radius", &SM::demonstration_radius)};

// An optional point [x, y, z] (unset: derived from the room).
FieldOf<RenderParams> pointField(std::string key,
                                 std::optional<Eigen::Vector3d> RenderParams::*member) {
  return {std::move(key),
          [member](MapReader& m, const std::string& k, RenderParams& p) {
            if (const auto f = m.get(k))
              if (const auto v = m.reader().numbers(*f, {3})) p.*member = Eigen::Vector3d(*v);
          },
          nullptr};
}

const FieldTable<RenderParams> kRender = {
    integerField("width", &RenderParams::width),
    integerField("height", &RenderParams::height),
    pointField("overview_eye", &RenderParams::overview_eye),
    pointField("overview_target", &RenderParams::overview_target),
    degreesField("overview_fovy", &RenderParams::overview_fovy),
    integerField("camera_width", &RenderParams::camera_width),
    choiceField("overview_framing", &RenderParams::overview_framing, "framing", {"step", "room"},
                &parseOverviewFraming)};

// A part of `parameters:` read by its table and checked by its struct's validate().
template <typename P>
void readChecked(Context& ctx, const YamlField& field, const FieldTable<P>& table, P& p) {
  MapReader m(ctx.reader, field, fieldKeys(table));
  readFields(m, table, p);
  reportParameterErrors(ctx.reader, field, p.validate());
}

// The question's scenes: a list of the scenario's scene names.
std::vector<std::string> readSceneNames(Context& ctx, const YamlField& field) {
  std::vector<std::string> names;
  const auto items = ctx.reader.list(field);
  if (!items) return names;
  for (const YamlField& item : *items) {
    const auto name = ctx.reader.string(item);
    if (!name) continue;
    const std::vector<std::string> known = ctx.scene_names.value_or(std::vector<std::string>{});
    if (std::find(known.begin(), known.end(), *name) == known.end()) {
      ctx.reader.error(item, "unknown scene '" + *name + "'" + didYouMean(*name, known, true));
      continue;
    }
    names.push_back(*name);
  }
  return names;
}

void readStateMachine(Context& ctx, const YamlField& field, StateMachineParameters& p) {
  MapReader m(ctx.reader, field, fieldKeys(kStateMachine, {"find"}));
  readFields(m, kStateMachine, p);
  if (const auto f = m.get("find")) p.find = readSceneNames(ctx, *f);
  reportParameterErrors(ctx.reader, field, p.validate());
}

void readNbv(Context& ctx, const YamlField& field, nbv::NbvSettings& p) {
  readNbvSettings(ctx.reader, field, NbvKeys::Scenario, p);
  reportParameterErrors(ctx.reader, field, p.validate());
}

}  // namespace

Parameters readParameters(Context& ctx, const YamlField& field) {
  Parameters p;
  MapReader m(ctx.reader, field, {"seed", "recognition", "nbv", "state_machine", "render"});
  if (const auto f = m.get("seed")) p.seed = ctx.reader.unsignedInteger(*f).value_or(p.seed);
  if (const auto f = m.get("recognition")) readChecked(ctx, *f, kRecognition, p.recognition);
  if (const auto f = m.get("nbv")) readNbv(ctx, *f, p.nbv);
  if (const auto f = m.get("state_machine")) readStateMachine(ctx, *f, p.state_machine);
  if (const auto f = m.get("render")) readChecked(ctx, *f, kRender, p.render);
  return p;
}

}  // namespace asr::sim::scenario_io
