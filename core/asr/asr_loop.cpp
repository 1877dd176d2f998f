#include "core/asr/asr_loop.h"

#include <stdexcept>
#include <utility>

#include "core/asr/asr_states.h"
#include "core/asr/loop_context.h"

namespace asr {

RunReport runAsr(RobotInterface& robot, std::shared_ptr<const IdentityCatalogue> catalogue,
                 const Scenario& scenario, const ism::SceneModelSet& models,
                 const AsrParameters& params, std::uint64_t seed, const AsrCallbacks& callbacks) {
  LoopContext ctx(robot, std::move(catalogue), scenario, models, params, seed, callbacks);
  State state = State::ObjectDetection;
  while (true) {
    ctx.log.enter();
    ctx.detail.clear();
    const Outcome outcome = runState(state, ctx);
    const std::optional<Target> to = transitionOf(state, outcome);
    if (!to)
      throw std::logic_error(std::string("no transition from ") + stateName(state) + " on " +
                             outcomeName(outcome));
    const TransitionRecord& record = ctx.log.leave(state, outcome, *to, ctx.detail);
    if (callbacks.on_transition) ctx.log.offClock([&] { callbacks.on_transition(record); });
    if (to->terminal) {
      ctx.report.outcome = to->result;
      break;
    }
    state = to->state;
  }
  ctx.flushStep();

  RunReport report = std::move(ctx.report);
  for (const auto& s : ctx.scenes) report.scenes.push_back({s.name, s.confidence, s.complete});
  report.sim_time_s = ctx.log.simNow();
  report.wall_time_s = ctx.log.wallNow();
  report.observer_wall_s = ctx.log.observerWall();
  report.states = ctx.log.stats();
  report.transitions = ctx.log.records();
  return report;
}

}  // namespace asr
