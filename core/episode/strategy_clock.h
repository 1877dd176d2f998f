#pragma once
// A strategy's two clocks (docs/asr-loop.md, "Times"): simulated time as the episode reports it
// (set by the strategy from Episode::time() and the times of each look), and wall time of the
// strategy's own work while it runs (between next() and the action it returns) plus the robot's
// wall time of each look, credited to the state that asked for it. Observers (pictures,
// progress) run off the wall clock.

#include <chrono>

namespace asr {

class StrategyClock {
 public:
  // The strategy runs again (next() was called), at simulated time `sim_now_s`.
  void resume(double sim_now_s);
  // The strategy returns an action; wall time stops until resume().
  void suspend();
  // The robot's work of a look: simulated time moves on to `sim_now_s`, and `wall_s` seconds of
  // the robot's wall time count as the strategy's.
  void advance(double sim_now_s, double wall_s);

  double simNow() const { return sim_now_s_; }  // s since the episode's start
  double wallNow() const;  // s of the strategy's and its looks' wall time, observers excluded

  // Runs `observer` off the wall clock: its time counts only in observerWall().
  template <class F>
  void offClock(F&& observer) {
    const auto t0 = std::chrono::steady_clock::now();
    observer();
    observer_wall_s_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  double observerWall() const { return observer_wall_s_; }

 private:
  double sim_now_s_ = 0;
  bool running_ = false;
  std::chrono::steady_clock::time_point resumed_at_;
  double wall_before_s_ = 0;  // running time of earlier next() calls and credited looks
  double observer_wall_s_ = 0;
};

}  // namespace asr
