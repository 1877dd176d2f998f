#pragma once
// A small scenario for the ASR loop's tests, built in code: a 6 m x 5 m room with one table and
// three boxes (a, b close together, c further right), scene "breakfast" demonstrated by sliding
// each box in its own 10 cm square (different phases, so relative poses vary), and the robot in
// front of box a.

#include "core/ism/ism_model.h"
#include "core/scenario/scenario.h"

namespace asr::testing {

Scenario tableScenario();
// tableScenario with a second scene, "lunch" (boxes d and e demonstrated on a 0.5 m side table
// at (5, 1)), absent from the constellation.
Scenario tableScenarioWithAbsentLunch();
// The scene models learnt from the scenario's demonstrations (trees, default parameters).
ism::SceneModelSet learnModels(const Scenario& scenario);

}  // namespace asr::testing
