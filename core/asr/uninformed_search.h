#pragma once
// The uninformed search (US), the paper's baseline (Sec. I footnote 1, Sec. VII-D footnote 15):
// the tour of core/asr/uninformed_tour.h (grid positions reduced to promising points, the robot
// turned towards the furniture, the views of a tessellated sphere within the PTU limits) with a
// detection of every object type still missing at every view, until all objects of all scene
// models are found or the tour's views run out. No true object pose and no relation is used.
// States: US_TOUR_PLANNING, then MOVE_TO_VIEW and OBJECT_DETECTION per view, then one
// SCENE_RECOGNITION over everything found (docs/asr-loop.md, "Uninformed search").

#include <functional>
#include <memory>

#include "core/asr/asr_parameters.h"
#include "core/asr/identity_catalogue.h"
#include "core/asr/robot_interface.h"
#include "core/asr/run_report.h"
#include "core/asr/uninformed_tour.h"
#include "core/ism/ism_model.h"
#include "core/scenario/scenario.h"

namespace asr {

// Runs US from the robot's current configuration. The searched objects are the leaf objects of
// `models`, ids of `catalogue` (the run's, the robot's too); the tour is planned in `scenario`;
// scene recognition uses `asr_params.recognition`, the time limit is `asr_params.time_limit_s`
// (simulated s), the view limit `us_params.max_views`. Outcomes: AllScenesRecognized (every
// searched object found), ViewsExhausted (after the tour's last view), ViewLimit, TimeLimit. No
// random draw: a deterministic robot gives the same report (wall times aside). Throws
// std::invalid_argument for invalid parameters.
RunReport runUninformedSearch(
    RobotInterface& robot, std::shared_ptr<const IdentityCatalogue> catalogue,
    const Scenario& scenario, const ism::SceneModelSet& models, const AsrParameters& asr_params,
    const UninformedSearchParams& us_params = {},
    const std::function<void(const TransitionRecord&)>& on_transition = {});

}  // namespace asr
