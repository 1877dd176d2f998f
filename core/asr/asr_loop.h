#pragma once
// The Active Scene Recognition loop (paper Sec. VI-A/B, Fig. 1): runs the state machine of
// core/asr/state_machine.h against a robot until a terminal outcome, and reports what it found,
// every view, the time per state and every transition (core/episode/run_report.h).

#include <cstdint>
#include <functional>
#include <memory>

#include "core/asr/asr_parameters.h"
#include "core/asr/step_record.h"
#include "core/episode/budget.h"
#include "core/episode/identity_catalogue.h"
#include "core/episode/robot_interface.h"
#include "core/episode/run_report.h"
#include "core/ism/ism_model.h"
#include "core/world/known_world.h"

namespace asr {

struct AsrCallbacks {
  StepObserver on_step;                                        // one per NBV step (pictures)
  std::function<void(const TransitionRecord&)> on_transition;  // progress, as it happens
  // Every NBV estimation's problem as NBV_CALCULATION posed it (before any start-spacing retry),
  // with its 1-based count in the run: `asr run --nbv-problems` writes them for `asr nbv`.
  std::function<void(int estimate, const nbv::NbvProblem&)> on_nbv_problem;
  // Before each action of whatever strategy a run drives (sim::runSearch): may throw to end the
  // run between two looks (Ctrl-C in Python, docs/python.md).
  std::function<void()> before_action;
};

// Runs ASR from the robot's current configuration, in an episode with the budget
// state_machine.max_views and time_limit_s. `models` are the learnt scene models (one tree per
// scene); `catalogue` is the run's, made from the scenario and `models`, the robot's too: object
// types (lines of sight, detection runtimes, box sizes) and every id come from it. `world` gives
// the map the direct search plans on (no object pose). Every random draw comes from one
// std::mt19937_64 seeded with `seed`, so a deterministic robot gives the same report (wall times
// aside). Throws std::invalid_argument for models without a scene, std::out_of_range for models
// the catalogue was not made with, std::logic_error if a state returns an outcome the table
// lacks.
RunReport runAsr(RobotInterface& robot, std::shared_ptr<const IdentityCatalogue> catalogue,
                 const KnownWorld& world, const ism::SceneModelSet& models,
                 const AsrParameters& params, std::uint64_t seed,
                 const AsrCallbacks& callbacks = {});

// The budget of an ASR episode: state_machine.max_views and time_limit_s.
inline Budget asrBudget(const AsrParameters& params) {
  return {params.max_views, params.time_limit_s};
}

}  // namespace asr
