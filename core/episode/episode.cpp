#include "core/episode/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace asr {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool finite(const RobotConfiguration& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.heading) &&
         std::isfinite(c.pan) && std::isfinite(c.tilt);
}

}  // namespace

Episode::Episode(RobotInterface& robot, std::shared_ptr<const IdentityCatalogue> catalogue,
                 Budget budget)
    : robot_(robot), catalogue_(std::move(catalogue)), budget_(budget), start_s_(robot.time()) {
  if (!catalogue_) throw std::invalid_argument("an episode needs the run's identity catalogue");
  if (budget_.max_views < 1 || !(budget_.time_limit_s > 0))
    throw std::invalid_argument("an episode's budget needs at least one view and a positive time");
  const RobotConfiguration start = robot_.configuration();
  path_W_.emplace_back(start.x, start.y);
}

const LookResult* Episode::look(Look look) {
  if (ended()) throw std::logic_error("the episode has ended: no more looks");
  for (const TypeId t : look.types)
    if (t.value < 0 || t.value >= catalogue_->typeCount())
      throw std::invalid_argument("look: object type " + std::to_string(t.value) +
                                  " is not in the episode's catalogue");
  if (look.goal && !finite(*look.goal))
    throw std::invalid_argument("look: the goal configuration is not finite");
  if (views_ >= budget_.max_views) {
    outcome_ = RunOutcome::ViewLimit;
    return nullptr;
  }
  if (time() >= budget_.time_limit_s) {
    outcome_ = RunOutcome::TimeLimit;
    return nullptr;
  }
  LookResult r;
  r.before = robot_.configuration();
  r.move.reached = r.before;
  if (look.goal) {
    const auto t0 = std::chrono::steady_clock::now();
    r.move = robot_.moveTo(*look.goal);
    r.move_wall_s = secondsSince(t0);
    distance_m_ += r.move.distance_m;
    extendPath(r.move);
  }
  r.time_after_move_s = time();
  r.time_after_detection_s = r.time_after_move_s;
  if (r.move.status == MoveStatus::Reached) {
    const auto t0 = std::chrono::steady_clock::now();
    r.detection = robot_.detect(look.types);
    r.detection_wall_s = secondsSince(t0);
    r.detected = true;
    r.time_after_detection_s = time();
    ++views_;
    merge(r.detection.detections);
  }
  r.reached = robot_.configuration();
  r.cameras = robot_.cameraPoses();
  r.path_end = path_W_.size();
  r.look = std::move(look);
  looks_.push_back(std::move(r));
  return &looks_.back();
}

void Episode::stop(Answer answer) {
  if (ended()) throw std::logic_error("the episode has ended already");
  // An outcome may not claim more than its answer holds (docs/asr-loop.md, "Outcomes").
  const auto incomplete = [](const SceneAnswer& s) { return s.asked && !s.complete; };
  if (answer.reason == RunOutcome::AllScenesRecognized &&
      std::any_of(answer.scenes.begin(), answer.scenes.end(), incomplete))
    throw std::logic_error(
        "a strategy stopped with all_scenes_recognized and an incomplete scene it was asked for");
  outcome_ = answer.reason;
  answer_ = std::move(answer);
}

void Episode::setAnswer(Answer answer) {
  if (!ended()) throw std::logic_error("setAnswer: the episode has not ended; stop() it");
  answer_ = std::move(answer);
}

void Episode::extendPath(const MoveResult& move) {
  path_W_.insert(path_W_.end(), move.path_W.begin(), move.path_W.end());
  // A robot that does not trace its drive still ends the path where it stands.
  const Eigen::Vector2d reached(move.reached.x, move.reached.y);
  if (path_W_.back() != reached) path_W_.push_back(reached);
}

void Episode::merge(const std::vector<Detection>& detections) {
  for (const Detection& d : detections) {
    bool known = false;
    for (ObjectEstimate& e : world_model_)
      if (e.estimate.object == d.object) {
        mergeDetection(e, d);
        known = true;
        break;
      }
    if (!known) world_model_.push_back({d, 1});
  }
}

}  // namespace asr
