#include "core/asr/transition_log.h"

namespace asr {

TransitionLog::TransitionLog(const RobotInterface& robot)
    : robot_(robot), sim_start_(robot.time()), wall_start_(std::chrono::steady_clock::now()) {}

double TransitionLog::simNow() const { return robot_.time() - sim_start_; }

double TransitionLog::wallNow() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count() -
         observer_wall_s_;
}

void TransitionLog::enter() {
  sim_entered_ = simNow();
  wall_entered_ = wallNow();
}

const TransitionRecord& TransitionLog::leave(State state, Outcome outcome, const Target& to,
                                             std::string detail) {
  TransitionRecord r;
  r.state = stateName(state);
  r.machine = machineOf(state);
  r.outcome = outcomeName(outcome);
  r.next = to.terminal ? outcomeName(to.result) : stateName(to.state);
  r.sim_time_s = simNow();
  r.wall_time_s = wallNow();
  r.sim_duration_s = r.sim_time_s - sim_entered_;
  r.wall_duration_s = r.wall_time_s - wall_entered_;
  r.detail = std::move(detail);
  StateStats& s = stats_[r.state];
  ++s.count;
  s.total_sim_s += r.sim_duration_s;
  s.total_wall_s += r.wall_duration_s;
  records_.push_back(std::move(r));
  return records_.back();
}

}  // namespace asr
