#pragma once
// What every picture of an NBV step shares and what does not change during a run: the
// scenario, the constellation's true objects, and the NBV's sensor model (stereo baseline,
// frustum, stereo mode), so "inside the NBV" means what it means to the NBV search.

#include "core/nbv/nbv_parameters.h"
#include "core/scenario/scenario.h"

namespace asr::sim {

struct StepScene {
  const Scenario& scenario;
  const Constellation& constellation;
  nbv::NbvParameters nbv;  // NbvParameters(scenario.parameters.nbv, scenario.robot)
};

}  // namespace asr::sim
