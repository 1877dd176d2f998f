#include "core/asr/state_machine_parameters.h"

#include <stdexcept>

namespace asr {

ParameterErrors StateMachineParameters::validate() const {
  ParameterCheck c;
  c.nonNegative("min_utility_for_moving", min_utility_for_moving);  // a sum of pose utilities
  c.unitInterval("too_many_deactivated_ratio", too_many_deactivated_ratio);
  c.unitInterval("required_scene_confidence", required_scene_confidence);
  c.positiveCount("max_views", max_views);
  c.atMost("max_views", max_views, 1000, "every view keeps a step record and its pictures");
  c.positive("time_limit", time_limit_s);
  c.atMost("time_limit", time_limit_s, 604800, "one simulated week");
  c.nonNegative("viewport_distance", viewport_distance);
  c.degreesInRange("viewport_angle", viewport_angle, 0, 180, false, false);
  c.positiveCount("remaining_attempts", remaining_attempts);
  c.nonNegative("nbv_retries", nbv_retries);
  c.atMost("nbv_retries", nbv_retries, 4, "each retry rates a whole-map grid four times as fine");
  c.positiveCount("importance_resampled_size", importance_resampled_size);
  c.atMost("importance_resampled_size", importance_resampled_size, 10000,
           "each draw predicts a cloud of poses");
  c.positive("prediction_generation_factor", prediction_generation_factor);
  c.atMost("prediction_generation_factor", prediction_generation_factor, 100,
           "the predicted poses grow with it");
  c.positive("direct_search_radius", direct_search_radius);
  c.degreesInRange("prediction_orientation_error", prediction_orientation_error, 0, 90, false,
                   false);
  c.nonNegative("widening_steps", widening_steps);
  c.atMost("widening_steps", widening_steps, 10, "each step searches every instance again");
  c.nonNegative("support_distance", support_distance);
  c.atMost("support_distance", support_distance, 100, "larger than any room");
  c.atMost("direct_search_radius", direct_search_radius, 100, "larger than any room");
  c.inRange("absence_probability", absence_probability, 0, 0.5, false, true);
  c.inRange("presence_prior", presence_prior, 0, 1, true, true);
  c.unitInterval("look_miss_probability", look_miss_probability);
  c.unitInterval("unmatched_likelihood", unmatched_likelihood);
  c.unitInterval("demonstration_weight", demonstration_weight);
  c.positive("demonstration_radius", demonstration_radius);
  c.atMost("demonstration_radius", demonstration_radius, 100, "larger than any room");
  for (std::size_t i = 0; i < find.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (find[i] == find[j]) c.fail("find", "names scene '" + find[i] + "' twice");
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

SeenTest parseSeenTest(const std::string& name) {
  if (name == "whole_box") return SeenTest::WholeBox;
  if (name == "centre") return SeenTest::Centre;
  throw std::invalid_argument("unknown seen test '" + name + "' (expected whole_box or centre)");
}

const char* toString(SeenTest test) { return test == SeenTest::WholeBox ? "whole_box" : "centre"; }

UpdateFallback parseUpdateFallback(const std::string& name) {
  if (name == "centres") return UpdateFallback::CurrentViewCentres;
  if (name == "nbv") return UpdateFallback::Nbv;
  throw std::invalid_argument("unknown update fallback '" + name + "' (expected centres or nbv)");
}

const char* toString(UpdateFallback fallback) {
  return fallback == UpdateFallback::CurrentViewCentres ? "centres" : "nbv";
}

}  // namespace asr
