#include "core/asr/uninformed_search.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/asr/scene_answers.h"
#include "core/episode/run_episode.h"

namespace asr {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ",") + s;
  return out;
}

}  // namespace

Budget usBudget(const AsrParameters& asr_params, const UninformedSearchParams& us_params) {
  return {us_params.max_views, asr_params.time_limit_s};
}

UninformedSearchStrategy::UninformedSearchStrategy(
    std::shared_ptr<const IdentityCatalogue> catalogue, const KnownWorld& world,
    const ism::SceneModelSet& models, const AsrParameters& asr_params,
    const UninformedSearchParams& us_params,
    std::function<void(const TransitionRecord&)> on_transition)
    : catalogue_(std::move(catalogue)),
      world_(world),
      models_(models),
      recognizer_(models, asr_params.recognition),
      required_confidence_(asr_params.required_scene_confidence),
      us_params_(us_params),
      on_transition_(std::move(on_transition)) {
  throwIfInvalid(us_params.validate(), "uninformed search");
  for (const ObjectId o : sceneObjects(models_, *catalogue_)) missing_.insert(o);
}

void UninformedSearchStrategy::leave(const char* state, const char* outcome, std::string next,
                                     std::string detail) {
  const TransitionRecord& r = log_.leave(state, "US", outcome, std::move(next), std::move(detail));
  if (on_transition_) log_.clock().offClock([&] { on_transition_(r); });
}

std::string UninformedSearchStrategy::decide(const Episode& episode) {
  if (missing_.empty())
    end_ = RunOutcome::AllObjectsFound;
  else if (stop_ >= tour_->stops.size())
    end_ = RunOutcome::ViewsExhausted;
  else if (episode.views() >= episode.budget().max_views)
    end_ = RunOutcome::ViewLimit;
  else if (log_.simNow() >= episode.budget().time_limit_s)
    end_ = RunOutcome::TimeLimit;
  return end_ ? "SCENE_RECOGNITION" : "MOVE_TO_VIEW";
}

void UninformedSearchStrategy::finishLook(const Episode& episode, const LookResult& look) {
  StrategyClock& clock = log_.clock();
  clock.advance(look.time_after_move_s, look.move_wall_s);
  base_ = look.move.reached;
  if (!look.detected) {
    ++stop_, view_ = 0;  // the rest of this stop's views are skipped
    leave("MOVE_TO_VIEW", "move_failed", decide(episode), look.move.message);
    return;
  }
  leave("MOVE_TO_VIEW", "reached", "OBJECT_DETECTION",
        "stop " + std::to_string(stop_ + 1) + " view " + std::to_string(view_ + 1));
  log_.enter();
  clock.advance(look.time_after_detection_s, look.detection_wall_s);
  std::vector<std::string> new_names;
  for (const Detection& d : look.detection.detections) {
    if (missing_.erase(d.object) == 0) continue;  // not searched, or found before
    found_.push_back(d);
    new_names.push_back(catalogue_->typeName(catalogue_->typeOf(d.object)));
  }
  if (++view_ == tour_->stops[stop_].views.size()) ++stop_, view_ = 0;
  leave("OBJECT_DETECTION", new_names.empty() ? "no_objects_found" : "found_objects",
        decide(episode), join(new_names));
}

Action UninformedSearchStrategy::next(const Episode& episode) {
  if (stopped_) throw std::logic_error("the uninformed search has stopped: no next action");
  log_.clock().resume(episode.time());
  if (!tour_) {
    log_.enter();
    const RobotConfiguration start = episode.configuration();
    base_ = start;
    tour_ = planUninformedTour(world_, episode.map(), {start.x, start.y}, us_params_);
    std::ostringstream d;
    std::size_t views = 0;
    for (const TourStop& s : tour_->stops) views += s.views.size();
    d << tour_->stops.size() << " stops, " << views << " views; " << tour_->covered_samples
      << " of " << tour_->surface_samples << " surface samples seen, " << tour_->covered_targets
      << " (sample, side) targets";
    leave("US_TOUR_PLANNING", "planned_tour", decide(episode), d.str());
  } else if (looking_) {
    looking_ = false;
    const LookResult* look = episode.lastLook();
    if (look == nullptr) throw std::logic_error("US asked for a look the episode did not make");
    finishLook(episode, *look);
  }
  if (!end_) {
    const TourStop& s = tour_->stops[stop_];
    const PanTilt& v = s.views[view_];
    // The first view of a stop drives there; the others only turn the PTU at the reached base.
    const RobotConfiguration goal =
        view_ == 0 ? RobotConfiguration{s.x, s.y, s.heading, v.pan, v.tilt}
                   : RobotConfiguration{base_.x, base_.y, base_.heading, v.pan, v.tilt};
    log_.enter();
    looking_ = true;
    log_.clock().suspend();
    return Action::lookAt({goal, typesOf(*catalogue_, missing_)});
  }
  log_.enter();
  Answer answer = answerSoFar();
  if (*end_ == RunOutcome::AllObjectsFound)  // every object found: were the scenes recognised?
    end_ = everythingFoundOutcome(answer.scenes, required_confidence_);
  answer.reason = *end_;
  leave("SCENE_RECOGNITION", "recognized_scenes", outcomeName(*end_),
        std::to_string(found_.size()) + " objects found");
  stopped_ = true;
  log_.clock().suspend();
  return Action::stopWith(std::move(answer));
}

Answer UninformedSearchStrategy::answerSoFar() const {
  Answer answer;
  answer.found = found_;
  answer.scenes = recogniseScenes(models_, *catalogue_, recognizer_, found_);
  return answer;
}

RunReport runUninformedSearch(RobotInterface& robot,
                              std::shared_ptr<const IdentityCatalogue> catalogue,
                              const KnownWorld& world, const ism::SceneModelSet& models,
                              const AsrParameters& asr_params,
                              const UninformedSearchParams& us_params,
                              const std::function<void(const TransitionRecord&)>& on_transition) {
  UninformedSearchStrategy strategy(catalogue, world, models, asr_params, us_params, on_transition);
  Episode episode(robot, std::move(catalogue), usBudget(asr_params, us_params));
  return runEpisode(episode, strategy);
}

}  // namespace asr
