#include "core/asr/asr_strategy.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "core/asr/asr_model.h"
#include "core/asr/asr_states.h"
#include "core/asr/loop_context.h"
#include "core/episode/run_episode.h"

namespace asr {

AsrStrategy::AsrStrategy(std::shared_ptr<const IdentityCatalogue> catalogue,
                         const KnownWorld& world, const ism::SceneModelSet& models,
                         const AsrParameters& params, std::uint64_t seed, AsrCallbacks callbacks,
                         DetectorModel detector)
    : params_(params), callbacks_(std::move(callbacks)), detector_(detector) {
  model_ = std::make_unique<const AsrModel>(std::move(catalogue), world, models, params_,
                                            callbacks_, detector_);
  ctx_ = std::make_unique<LoopContext>(*model_, world, seed);
}

AsrStrategy::~AsrStrategy() = default;

Action AsrStrategy::next(const Episode& episode) {
  if (stopped_) throw std::logic_error("ASR has stopped: no next action");
  LoopContext& ctx = *ctx_;
  ctx.episode = &episode;
  ctx.log.clock().resume(episode.time());
  if (!started_) {
    started_ = true;
    ctx.start();
  }
  if (looking_) {
    looking_ = false;
    const LookResult* look = episode.lastLook();
    if (look == nullptr) throw std::logic_error("ASR asked for a look the episode did not make");
    if (std::optional<Action> stop = finishLook(*look)) return std::move(*stop);
  }
  while (true) {
    ctx.log.enter();
    ctx.detail.clear();
    if (std::optional<Look> look = lookOf(state_, ctx)) {
      looking_ = true;
      ctx.log.clock().suspend();
      return Action::lookAt(std::move(*look));
    }
    if (std::optional<Action> stop = transit(runState(state_, ctx))) return std::move(*stop);
  }
}

std::optional<Action> AsrStrategy::finishLook(const LookResult& look) {
  LoopContext& ctx = *ctx_;
  StrategyClock& clock = ctx.log.clock();
  if (state_ == State::ObjectDetection) {
    clock.advance(look.time_after_detection_s, look.detection_wall_s);
    return transit(initialObjectDetection(ctx, look.detection));
  }
  // MOVE_TO_VIEW (or DIRECT_SEARCH's move), then its OBJECT_DETECTION when the robot got there.
  clock.advance(look.time_after_move_s, look.move_wall_s);
  const Outcome moved =
      state_ == State::MoveToView ? moveToView(ctx, look.move) : directMove(ctx, look.move);
  if (std::optional<Action> stop = transit(moved)) return stop;
  const bool detecting = state_ == State::SearchDetection || state_ == State::DirectDetection;
  if (detecting != look.detected)
    throw std::logic_error("the look's detection does not match the state machine's");
  if (!detecting) return std::nullopt;
  ctx.log.enter();
  ctx.detail.clear();
  clock.advance(look.time_after_detection_s, look.detection_wall_s);
  return transit(state_ == State::SearchDetection ? searchDetection(ctx, look.detection)
                                                  : directDetection(ctx, look.detection));
}

std::optional<Action> AsrStrategy::transit(Outcome outcome) {
  LoopContext& ctx = *ctx_;
  const std::optional<Target> to = transitionOf(state_, outcome);
  if (!to)
    throw std::logic_error(std::string("no transition from ") + stateName(state_) + " on " +
                           outcomeName(outcome));
  const TransitionRecord& record =
      ctx.log.leave(stateName(state_), machineOf(state_), outcomeName(outcome),
                    to->terminal ? outcomeName(to->result) : stateName(to->state), ctx.detail);
  if (callbacks_.on_transition) ctx.log.clock().offClock([&] { callbacks_.on_transition(record); });
  if (!to->terminal) {
    state_ = to->state;
    return std::nullopt;
  }
  ctx.flushStep();
  stopped_ = true;
  ctx.log.clock().suspend();
  return stopWithAnswerSoFar(*this, to->result);
}

Answer AsrStrategy::answerSoFar() const {
  Answer answer;
  answer.found = ctx_->found;
  for (const SceneSnapshot& s : ctx_->scenes)
    answer.scenes.push_back({s.name, s.confidence, s.complete, s.presence, s.asked, s.verdict});
  return answer;
}

StrategyLog AsrStrategy::log() const { return ctx_->log.log(); }

RunReport runAsr(RobotInterface& robot, std::shared_ptr<const IdentityCatalogue> catalogue,
                 const KnownWorld& world, const ism::SceneModelSet& models,
                 const AsrParameters& params, std::uint64_t seed, const AsrCallbacks& callbacks) {
  Episode episode(robot, catalogue, asrBudget(params));
  AsrStrategy strategy(std::move(catalogue), world, models, params, seed, callbacks);
  return runEpisode(episode, strategy);
}

}  // namespace asr
