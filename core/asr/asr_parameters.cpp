#include "core/asr/asr_parameters.h"

#include <stdexcept>

namespace asr {

InstanceSelection parseInstanceSelection(const std::string& name) {
  if (name == "greedy") return InstanceSelection::Greedy;
  if (name == "resampling") return InstanceSelection::Resampling;
  throw std::invalid_argument("unknown instance selection '" + name +
                              "' (expected greedy or resampling)");
}

const char* toString(InstanceSelection selection) {
  return selection == InstanceSelection::Greedy ? "greedy" : "resampling";
}

AsrParameters asrParametersFrom(const Scenario& scenario) {
  const StateMachineParams& sm = scenario.parameters.state_machine;
  AsrParameters p;
  p.min_utility_for_moving = sm.min_utility_for_moving;
  p.too_many_deactivated_ratio = sm.too_many_deactivated_ratio;
  p.required_scene_confidence = sm.required_scene_confidence;
  p.max_views = sm.max_views;
  p.time_limit_s = sm.time_limit_s;
  p.filter_viewports = sm.filter_viewports;
  p.viewport_distance = sm.viewport_distance;
  p.viewport_angle = sm.viewport_angle;
  p.remaining_attempts = sm.remaining_attempts;
  p.instance_selection = parseInstanceSelection(sm.instance_selection);
  p.importance_resampled_size = sm.importance_resampled_size;
  p.prediction_generation_factor = sm.prediction_generation_factor;
  p.aim_views = sm.aim_views;
  if (p.max_views < 1 || p.remaining_attempts < 1 || p.importance_resampled_size < 1 ||
      !(p.prediction_generation_factor > 0) || !(p.time_limit_s > 0))
    throw std::invalid_argument(
        "state machine: max_views, remaining_attempts, importance_resampled_size, "
        "prediction_generation_factor and time_limit must be > 0");

  const RecognitionParams& r = scenario.parameters.recognition;
  p.recognition.sensitivity = r.sensitivity;
  p.recognition.max_angle_deviation = r.max_orientation_deviation;
  p.recognition.rater = r.rater == "apo" ? ism::RaterType::Apo : ism::RaterType::Simple;

  p.nbv = nbv::nbvParametersFrom(scenario.parameters.nbv, scenario.robot);
  return p;
}

}  // namespace asr
