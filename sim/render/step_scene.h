#pragma once
// What every picture of an NBV step shares and what does not change during a run: the
// scenario and the constellation's true objects. What the NBV search used (its parameters,
// which predictions its view sees) comes with each step (core/asr/step_record.h).

#include "core/scenario/scenario.h"

namespace asr::sim {

struct StepScene {
  const Scenario& scenario;
  const Constellation& constellation;
};

}  // namespace asr::sim
