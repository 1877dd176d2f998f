#pragma once
// The ASR state machine's settings (paper Sec. VI-A; docs/asr-loop.md): a scenario's
// `parameters.state_machine` section (docs/scenario-format.md). Metres, radians, seconds.

#include <string>

#include "core/common/parameter_check.h"

namespace asr {

// How POSE_PREDICTION takes instances from the buffer of incomplete scene instances.
enum class InstanceSelection {
  Greedy,      // paper Sec. VI-A: the best-rated instance, ties drawn at random
  Resampling,  // original system: importance_resampled_size draws ~ confidence
};

struct StateMachineParameters {
  double min_utility_for_moving = 0.1;      // NBVs whose unnormalised U(V, T) is less end the cloud
  double too_many_deactivated_ratio = 0.8;  // an object with this share of lines retired is dropped
  double required_scene_confidence = 0.85;  // a complete instance counts from this confidence on
  int max_views = 50;                       // views with a detection, the initial one included
  double time_limit_s = 3600;               // simulated seconds; key time_limit
  bool filter_viewports = true;             // stored views prevent searching a view twice (VI-A)
  double viewport_distance = 0.225;         // m, stored views closer than this ...
  double viewport_angle = 0.2617993877991494;  // rad (15 deg), ... and turned less are equal
  int remaining_attempts = 1;  // views that retire no line before the cloud is dropped
  InstanceSelection instance_selection = InstanceSelection::Greedy;
  int importance_resampled_size = 20;         // resampling: instances drawn per cloud
  double prediction_generation_factor = 1.0;  // scales the poses predicted per object
  bool aim_views = true;                      // turn each NBV to the centre of its predictions

  // Every bad field under its key in the `state_machine:` section; empty when valid.
  ParameterErrors validate() const;
};

InstanceSelection parseInstanceSelection(const std::string& name);  // "greedy" | "resampling"
const char* toString(InstanceSelection selection);

}  // namespace asr
