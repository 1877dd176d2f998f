#pragma once
// A strategy's log of its states (docs/asr-loop.md, log.jsonl): every transition with simulated
// and wall time since the episode's start (core/episode/strategy_clock.h), and the time per
// state summed.

#include <string>
#include <vector>

#include "core/episode/run_report.h"
#include "core/episode/strategy.h"
#include "core/episode/strategy_clock.h"

namespace asr {

class TransitionLog {
 public:
  StrategyClock& clock() { return clock_; }
  const StrategyClock& clock() const { return clock_; }
  double simNow() const { return clock_.simNow(); }
  double wallNow() const { return clock_.wallNow(); }

  // Marks the start of the next state.
  void enter();
  // Records the end of `state` (of `machine`) with `outcome`, leading to `next` (a state or a
  // terminal outcome); returns the record.
  const TransitionRecord& leave(std::string state, std::string machine, std::string outcome,
                                std::string next, std::string detail);

  const std::vector<TransitionRecord>& records() const { return log_.transitions; }
  // The states, transitions and observers' wall time, for the report.
  StrategyLog log() const;

 private:
  StrategyClock clock_;
  double sim_entered_ = 0, wall_entered_ = 0;
  StrategyLog log_;
};

}  // namespace asr
