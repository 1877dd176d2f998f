#pragma once
// The ASR state machine's settings (paper Sec. VI-A; docs/asr-loop.md): a scenario's
// `parameters.state_machine` section (docs/scenario-format.md). Metres, radians, seconds.

#include <cmath>
#include <string>
#include <vector>

#include "core/common/parameter_check.h"

namespace asr {

// How POSE_PREDICTION takes instances from the buffer of incomplete scene instances.
enum class InstanceSelection {
  Greedy,      // paper Sec. VI-A: the best-rated instance, ties drawn at random
  Resampling,  // original system: importance_resampled_size draws ~ confidence
};

// Which predicted poses updateSet(V) counts as seen from view V (Sec. VI-B).
enum class SeenTest {
  WholeBox,  // ours: the pose's whole box inside the frustums, as the detector needs (seen_lines.h)
  Centre,    // paper: the pose (its box centre) inside the frustums
};

// What NBV_UPDATE_POINT_CLOUD does when updateSet(V_C) at a searched view retires no line.
enum class UpdateFallback {
  CurrentViewCentres,  // ours: updateSet(V_C) again, on the poses' centres
  Nbv,                 // paper Sec. VI-B: updateSet(V_N) at the NBV the robot was sent to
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
  // When no view rates, Algorithm 1 is run again with the start spacing halved, this often at
  // most (ours; 0 is the paper's single run).
  int nbv_retries = 2;
  SeenTest seen_test = SeenTest::WholeBox;
  UpdateFallback update_fallback = UpdateFallback::CurrentViewCentres;
  // Search uncovered support surfaces when no prediction is left (core/asr/direct_search.h);
  // false is the paper's behaviour: the run ends with predictions_exhausted.
  bool direct_search = true;
  // Sec. VII-C: when every instance's cloud was searched in vain, each is predicted again with
  // its poses turned about its found objects by N(0, (k * error)^2), k = 1 .. widening_steps
  // (core/asr/prediction_uncertainty.h); error in rad. 0 steps (or error) is the paper's.
  double prediction_orientation_error = 5.0 * M_PI / 180;
  int widening_steps = 2;
  // Predicted poses are placed on the support surfaces under or near them (at most this far,
  // m) or dropped (core/asr/support_placement.h); false keeps them where predicted.
  bool place_on_support = true;
  double support_distance = 0.3;
  double direct_search_radius = 0.5;  // m: surface points this close to a prediction count more
  // Objects already found hide the predictions behind them: such poses add no utility to an NBV
  // and keep their lines at the views they were hidden from (core/nbv/occlusion.h); false
  // rates and retires them as if nothing stood in between, as the paper does.
  bool occlusion_by_found_objects = true;

  // The episode's question (docs/asr-loop.md, "Questions and answers"): the scenes to decide,
  // present or absent; empty asks for every scene (the inventory). The run stops when each is
  // recognised or its presence is at most `absence_probability` (epsilon).
  std::vector<std::string> find;
  double absence_probability = 0.02;
  // The presence belief (core/asr/presence_belief.h): the prior presence of a scene, the chance
  // that a look holding a place misses the scene there (at least the detector's miss rate), and
  // the likelihood per shared object found outside a scene's instance.
  double presence_prior = 0.5;
  double look_miss_probability = 0.3;
  double unmatched_likelihood = 0.1;
  // Where a scene may stand (core/asr/scene_place_prior.h): this share of the prior on the
  // surface points within demonstration_radius (m) of its demonstrated object positions.
  double demonstration_weight = 0.5;
  double demonstration_radius = 0.3;

  // Every bad field under its key in the `state_machine:` section; empty when valid.
  ParameterErrors validate() const;
};

InstanceSelection parseInstanceSelection(const std::string& name);  // "greedy" | "resampling"
const char* toString(InstanceSelection selection);
SeenTest parseSeenTest(const std::string& name);  // "whole_box" | "centre"
const char* toString(SeenTest test);
UpdateFallback parseUpdateFallback(const std::string& name);  // "centres" | "nbv"
const char* toString(UpdateFallback fallback);

}  // namespace asr
