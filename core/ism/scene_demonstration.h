#pragma once
// Conversion of a scenario's demonstration (core/world/demonstration.h, trajectories of
// poses per time step with string ids) into the ISM data model's Demonstration with interned ids.

#include "core/ism/ism_model.h"
#include "core/world/demonstration.h"

namespace asr::ism {

// One track per trajectory, in file order, every object present at every time step. Type names
// and instance ids are interned into `names`' tables. Throws std::invalid_argument when the
// scene has no trajectories (e.g. it refers to a recording, which sim/io/ism/ism_sqlite loads),
// when the trajectories differ in length or are empty, or when an object appears twice.
Demonstration demonstrationFromScenario(const asr::SceneDemonstration& scene, SceneModelSet& names);

}  // namespace asr::ism
