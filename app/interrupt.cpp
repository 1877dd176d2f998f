#include "app/interrupt.h"

#include <atomic>
#include <csignal>

namespace asr::app {
namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "used from a signal handler");

extern "C" void onInterrupt(int signal) {
  if (g_interrupted.exchange(true)) {  // the second signal: the default action, at once
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

void installInterruptHandlers() {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
}

bool interrupted() { return g_interrupted.load(); }

}  // namespace asr::app
