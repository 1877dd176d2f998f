#pragma once
// --detection ideal|original of `asr run` and `asr evaluate` (docs/simulator.md, "Detection
// profiles"): the simulated detector's profile, replacing the scenario's whole
// `simulation.detection` section, so that a run or batch measures exactly the profile named.

#include <string>

#include <CLI/CLI.hpp>

#include "core/scenario/detection_profile.h"
#include "core/scenario/scenario.h"

namespace asr::app {

// Adds --detection into `profile` (empty: the scenario's); CLI11 refuses another name with exit 2,
// naming the accepted ones.
inline void addDetectionOption(CLI::App* cmd, std::string& profile) {
  cmd->add_option("--detection", profile,
                  "Detection profile, replacing the scenario's simulation.detection: ideal (half "
                  "of a box in view, both cameras, no errors) or original (the original system's "
                  "simulated recogniser: whole box, either camera, 10 % missed, 1 cm / 0.02 rad "
                  "noise); default: the scenario's (docs/simulator.md)")
      ->check(CLI::IsMember(detectionProfileNames()));
}

// The scenario's detection settings become those of `profile`, unless it is empty.
inline void applyDetectionOption(const std::string& profile, Scenario& s) {
  if (!profile.empty()) s.simulation.detection = detectionSettings(parseDetectionProfile(profile));
}

}  // namespace asr::app
