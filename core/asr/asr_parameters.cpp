#include "core/asr/asr_parameters.h"

#include "core/scenario/scenario.h"

namespace asr {

AsrParameters::AsrParameters(const Scenario& scenario)
    : StateMachineParameters(scenario.parameters.state_machine),
      recognition(scenario.parameters.recognition),
      nbv(scenario.parameters.nbv, scenario.robot) {
  throwIfInvalid(StateMachineParameters::validate(), "state machine");
  throwIfInvalid(recognition.validate(), "recognition");
  nbv::requireValid(nbv);
}

}  // namespace asr
