#pragma once
// The identity catalogue (core/episode/identity_catalogue.h) of a scenario: its object types,
// and every (type, instance id) it places (constellations) or demonstrates (scenes), the objects
// of `run` (the run's constellation, which need not be one of the scenario's, e.g. a shifted
// copy) and every leaf object of `models`. Throws std::invalid_argument for an object whose type
// the scenario does not declare.

#include "core/episode/identity_catalogue.h"
#include "core/ism/ism_model.h"
#include "core/scenario/scenario.h"

namespace asr {

IdentityCatalogue catalogueOf(const Scenario& scenario, const ism::SceneModelSet& models,
                              const Constellation& run);
IdentityCatalogue catalogueOf(const Scenario& scenario, const ism::SceneModelSet& models);
// Without scene models (a robot on its own, tools that only look at a world).
IdentityCatalogue catalogueOf(const Scenario& scenario);
IdentityCatalogue catalogueOf(const Scenario& scenario, const Constellation& run);

}  // namespace asr
