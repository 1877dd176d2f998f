#pragma once
// The uninformed search (US), the paper's baseline (Sec. I footnote 1, Sec. VII-D footnote 15),
// as a strategy (docs/strategies.md): the tour of core/asr/uninformed_tour.h (grid positions
// reduced to promising points, the robot turned towards the furniture, the views of a
// tessellated sphere within the PTU limits) with a detection of every object type still missing
// at every view, until all objects of all scene models are found or the tour's views run out. No
// true object pose and no relation is used. States: US_TOUR_PLANNING, then MOVE_TO_VIEW and
// OBJECT_DETECTION per view, then one SCENE_RECOGNITION over everything found (docs/asr-loop.md,
// "Uninformed search").

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "core/asr/asr_parameters.h"
#include "core/asr/uninformed_tour.h"
#include "core/episode/budget.h"
#include "core/episode/episode.h"
#include "core/episode/strategy.h"
#include "core/episode/transition_log.h"
#include "core/ism/ism_model.h"
#include "core/ism/recognizer.h"
#include "core/world/known_world.h"

namespace asr {

// US's budget: its own view cap (us_params.max_views, the tour is long) and the run's time limit.
Budget usBudget(const AsrParameters& asr_params, const UninformedSearchParams& us_params);

class UninformedSearchStrategy : public Strategy {
 public:
  // The searched objects are the leaf objects of `models` (which must outlive the strategy), ids
  // of `catalogue` (the episode's); the tour is planned in `world` at the first next(); scene
  // recognition uses `asr_params.recognition`. Outcomes: AllScenesRecognized (every searched
  // object found and every scene recognised), AllObjectsFound (found, not every scene
  // recognised), ViewsExhausted (after the tour's last view), ViewLimit, TimeLimit (the
  // episode's budget, usBudget). No random draw. Throws std::invalid_argument for invalid
  // parameters.
  UninformedSearchStrategy(std::shared_ptr<const IdentityCatalogue> catalogue,
                           const KnownWorld& world, const ism::SceneModelSet& models,
                           const AsrParameters& asr_params,
                           const UninformedSearchParams& us_params = {},
                           std::function<void(const TransitionRecord&)> on_transition = {});

  Action next(const Episode& episode) override;
  Answer answerSoFar() const override;
  StrategyLog log() const override { return log_.log(); }

 private:
  std::shared_ptr<const IdentityCatalogue> catalogue_;
  KnownWorld world_;
  const ism::SceneModelSet& models_;
  ism::Recognizer recognizer_;
  double required_confidence_;
  UninformedSearchParams us_params_;
  std::function<void(const TransitionRecord&)> on_transition_;
  TransitionLog log_;
  std::set<ObjectId> missing_;
  std::vector<Detection> found_;
  std::optional<UninformedTour> tour_;
  std::size_t stop_ = 0, view_ = 0;  // the next view to visit
  RobotConfiguration base_;          // where the robot stands after the last move
  std::optional<RunOutcome> end_;
  bool looking_ = false;
  bool stopped_ = false;

  // Decides what follows the current state: the next view, or the final recognition.
  std::string decide(const Episode& episode);
  void leave(const char* state, const char* outcome, std::string next, std::string detail);
  void finishLook(const Episode& episode, const LookResult& look);
};

// Runs US from the robot's current configuration in an episode with usBudget.
RunReport runUninformedSearch(
    RobotInterface& robot, std::shared_ptr<const IdentityCatalogue> catalogue,
    const KnownWorld& world, const ism::SceneModelSet& models, const AsrParameters& asr_params,
    const UninformedSearchParams& us_params = {},
    const std::function<void(const TransitionRecord&)>& on_transition = {});

}  // namespace asr
