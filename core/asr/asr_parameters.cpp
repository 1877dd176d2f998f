#include "core/asr/asr_parameters.h"

namespace asr {

AsrParameters::AsrParameters(const StateMachineParameters& state_machine,
                             const ism::RecognitionParams& recognition_,
                             const nbv::NbvSettings& nbv_, const Robot& robot)
    : StateMachineParameters(state_machine), recognition(recognition_), nbv(nbv_, robot) {
  throwIfInvalid(StateMachineParameters::validate(), "state machine");
  throwIfInvalid(recognition.validate(), "recognition");
  nbv::requireValid(nbv);
}

}  // namespace asr
