#pragma once
// Every setting of one ASR run in the units and types the loop uses: the state machine's
// thresholds (docs/asr-loop.md; docs/original-system.md, section 3), the recogniser's and the
// NBV estimator's parameters, all taken from a scenario.

#include <string>

#include "core/ism/recognizer.h"
#include "core/nbv/nbv_parameters.h"
#include "core/scenario/scenario.h"

namespace asr {

// How POSE_PREDICTION takes instances from the buffer of incomplete scene instances.
enum class InstanceSelection {
  Greedy,      // paper Sec. VI-A: the best-rated instance, ties drawn at random
  Resampling,  // original (docs/original-system.md, Scene-instance buffer): draws draws ~ confidence
};

struct AsrParameters {
  double min_utility_for_moving = 0.1;      // NBVs with less utility end the cloud
  double too_many_deactivated_ratio = 0.8;  // an object with this share of lines retired is dropped
  double required_scene_confidence = 0.85;  // a complete instance counts from this confidence on
  int max_views = 50;                       // views with a detection, the initial one included
  double time_limit_s = 3600;               // simulated seconds
  bool filter_viewports = true;             // stored views prevent searching a view twice (VI-A)
  double viewport_distance = 0.225;         // m
  double viewport_angle = 0.2617993877991494;  // rad (15 deg)
  int remaining_attempts = 1;               // views that retire no line before the cloud is dropped
  InstanceSelection instance_selection = InstanceSelection::Greedy;
  int importance_resampled_size = 20;
  double prediction_generation_factor = 1.0;
  bool aim_views = true;                    // turn each NBV to the centre of its predictions

  ism::RecognitionParams recognition;
  nbv::NbvParameters nbv;
};

// The scenario's parameters (and robot, for the NBV) converted; throws std::invalid_argument for
// an invalid value (e.g. an unknown instance selection).
AsrParameters asrParametersFrom(const Scenario& scenario);

InstanceSelection parseInstanceSelection(const std::string& name);  // "greedy" | "resampling"
const char* toString(InstanceSelection selection);

}  // namespace asr
