#pragma once
// Logs every transition of the state machine with simulated time (the robot's clock) and wall
// time (std::chrono::steady_clock), both since the run's start, and sums the time per state.
// Observers (pictures, progress) run off the wall clock, so that the states' wall times are the
// algorithm's alone, with or without pictures (docs/asr-loop.md).

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "core/asr/robot_interface.h"
#include "core/asr/run_report.h"
#include "core/asr/state_machine.h"

namespace asr {

class TransitionLog {
 public:
  // Both clocks start now.
  explicit TransitionLog(const RobotInterface& robot);

  double simNow() const;   // s since the start, robot clock
  double wallNow() const;  // s since the start, steady clock, without the observers' time

  // Runs `observer` off the wall clock: its time counts in no state and not in wallNow(), only
  // in observerWall().
  template <class F>
  void offClock(F&& observer) {
    const auto t0 = std::chrono::steady_clock::now();
    observer();
    observer_wall_s_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  double observerWall() const { return observer_wall_s_; }  // s, every offClock() call summed

  // Marks the start of the next state.
  void enter();
  // Records the end of `state` with `outcome`, leading to `to`; returns the record.
  const TransitionRecord& leave(State state, Outcome outcome, const Target& to, std::string detail);

  const std::vector<TransitionRecord>& records() const { return records_; }
  const std::map<std::string, StateStats>& stats() const { return stats_; }

 private:
  const RobotInterface& robot_;
  double sim_start_ = 0;
  std::chrono::steady_clock::time_point wall_start_;
  double sim_entered_ = 0, wall_entered_ = 0;
  double observer_wall_s_ = 0;
  std::vector<TransitionRecord> records_;
  std::map<std::string, StateStats> stats_;
};

}  // namespace asr
