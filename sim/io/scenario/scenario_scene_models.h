#pragma once
// The scene models of a scenario: one ISM tree learnt from each of its demonstrations (paper
// Sec. IV-B), reading sqlite recordings where a scene refers to one.

#include "core/ism/ism_model.h"
#include "core/ism/tree_builder.h"
#include "core/scenario/scenario.h"

namespace asr::sim {

// Throws std::invalid_argument when a recording lacks its pattern or a demonstration is invalid
// (and what sim::loadRecordings throws for a bad recording).
ism::SceneModelSet learnScenarioSceneModels(const Scenario& scenario,
                                            const ism::LearningParams& params = {});

}  // namespace asr::sim
