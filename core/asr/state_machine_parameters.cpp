#include "core/asr/state_machine_parameters.h"

#include <stdexcept>

namespace asr {

ParameterErrors StateMachineParameters::validate() const {
  ParameterCheck c;
  c.unitInterval("min_utility_for_moving", min_utility_for_moving);
  c.unitInterval("too_many_deactivated_ratio", too_many_deactivated_ratio);
  c.unitInterval("required_scene_confidence", required_scene_confidence);
  c.positiveCount("max_views", max_views);
  c.positive("time_limit", time_limit_s);
  c.nonNegative("viewport_distance", viewport_distance);
  c.degreesInRange("viewport_angle", viewport_angle, 0, 180, false, false);
  c.positiveCount("remaining_attempts", remaining_attempts);
  c.positiveCount("importance_resampled_size", importance_resampled_size);
  c.positive("prediction_generation_factor", prediction_generation_factor);
  return std::move(c).errors();
}

InstanceSelection parseInstanceSelection(const std::string& name) {
  if (name == "greedy") return InstanceSelection::Greedy;
  if (name == "resampling") return InstanceSelection::Resampling;
  throw std::invalid_argument("unknown instance selection '" + name +
                              "' (expected greedy or resampling)");
}

const char* toString(InstanceSelection selection) {
  return selection == InstanceSelection::Greedy ? "greedy" : "resampling";
}

}  // namespace asr
