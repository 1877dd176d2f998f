#include "core/episode/strategy_clock.h"

namespace asr {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void StrategyClock::resume(double sim_now_s) {
  sim_now_s_ = sim_now_s;
  if (running_) return;
  running_ = true;
  resumed_at_ = std::chrono::steady_clock::now();
}

void StrategyClock::suspend() {
  if (!running_) return;
  wall_before_s_ += secondsSince(resumed_at_);
  running_ = false;
}

void StrategyClock::advance(double sim_now_s, double wall_s) {
  sim_now_s_ = sim_now_s;
  wall_before_s_ += wall_s;
}

double StrategyClock::wallNow() const {
  return wall_before_s_ + (running_ ? secondsSince(resumed_at_) : 0.0) - observer_wall_s_;
}

}  // namespace asr
