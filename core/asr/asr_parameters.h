#pragma once
// Every setting of one ASR run: the state machine's thresholds (docs/asr-loop.md), the
// recogniser's parameters and the NBV estimator's, the latter with the robot's hardware. Made
// from a scenario when a run starts; the scenario holds each part once.

#include "core/asr/state_machine_parameters.h"
#include "core/ism/recognition_parameters.h"
#include "core/nbv/nbv_parameters.h"

namespace asr {

struct Scenario;

struct AsrParameters : StateMachineParameters {
  ism::RecognitionParams recognition;
  nbv::NbvParameters nbv;

  AsrParameters() = default;
  // The scenario's state-machine, recognition and NBV parameters, the NBV's with the scenario's
  // robot (NbvParameters(settings, robot)). Throws std::invalid_argument listing every invalid
  // field (the loader has reported them already for a loaded scenario).
  explicit AsrParameters(const Scenario& scenario);
};

}  // namespace asr
