#include "core/episode/transition_log.h"

#include <utility>

namespace asr {

void TransitionLog::enter() {
  sim_entered_ = simNow();
  wall_entered_ = wallNow();
}

const TransitionRecord& TransitionLog::leave(std::string state, std::string machine,
                                             std::string outcome, std::string next,
                                             std::string detail) {
  TransitionRecord r;
  r.state = std::move(state);
  r.machine = std::move(machine);
  r.outcome = std::move(outcome);
  r.next = std::move(next);
  r.sim_time_s = simNow();
  r.wall_time_s = wallNow();
  r.sim_duration_s = r.sim_time_s - sim_entered_;
  r.wall_duration_s = r.wall_time_s - wall_entered_;
  r.detail = std::move(detail);
  StateStats& s = log_.states[r.state];
  ++s.count;
  s.total_sim_s += r.sim_duration_s;
  s.total_wall_s += r.wall_duration_s;
  log_.transitions.push_back(std::move(r));
  return log_.transitions.back();
}

StrategyLog TransitionLog::log() const {
  StrategyLog out = log_;
  out.observer_wall_s = clock_.observerWall();
  return out;
}

}  // namespace asr
