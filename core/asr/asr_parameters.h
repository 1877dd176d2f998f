#pragma once
// Every setting of one ASR run: the state machine's thresholds (docs/asr-loop.md), the
// recogniser's parameters and the NBV estimator's, the latter with the robot's hardware. Made
// from a scenario's parts when a run starts (asrParametersOf, core/scenario/scenario.h); the
// scenario holds each part once.

#include "core/asr/state_machine_parameters.h"
#include "core/ism/recognition_parameters.h"
#include "core/nbv/nbv_parameters.h"
#include "core/robot/robot_description.h"

namespace asr {

struct AsrParameters : StateMachineParameters {
  ism::RecognitionParams recognition;
  nbv::NbvParameters nbv;

  AsrParameters() = default;
  // The state-machine, recognition and NBV parameters, the NBV's with the robot's hardware
  // (NbvParameters(settings, robot)). Throws std::invalid_argument listing every invalid field
  // (the loader has reported them already for a loaded scenario).
  AsrParameters(const StateMachineParameters& state_machine,
                const ism::RecognitionParams& recognition, const nbv::NbvSettings& nbv,
                const Robot& robot);

  // The paper's loop (strategy asr-paper): every choice of Sec. VI and Algorithms 1-3 that is a
  // parameter, set here and only here; what it leaves unspecified keeps the original's value
  // (docs/asr-loop.md, "The paper's loop"). Detection is the simulator's, not a parameter here.
  void usePapersLoop();
};

}  // namespace asr
