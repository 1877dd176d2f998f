#pragma once
// Drives one strategy through one episode, an action at a time, and reports it
// (docs/strategies.md): the views and distance from the episode's record, the objects and scenes
// from the strategy's answer, the states and transitions from its log.

#include <functional>

#include "core/episode/episode.h"
#include "core/episode/run_report.h"
#include "core/episode/strategy.h"

namespace asr {

// Asks `strategy` for actions and carries them out on `episode` until it stops or the budget
// ends it (then its answer so far is the answer). `before_action`, when given, is called before
// each action is asked for, whatever the strategy: it may throw to end the drive (an interrupt).
// Exceptions of the strategy and of `before_action` propagate; the episode is left as it was when
// they were thrown.
RunReport runEpisode(Episode& episode, Strategy& strategy,
                     const std::function<void()>& before_action = {});

// The report of an ended episode: views (every look whose detection ran), distance and
// simulated time from the episode, found objects and scenes from its answer, states and
// transitions from `log`, `wall_s` (the drive's wall time) less the observers'.
RunReport reportOf(const Episode& episode, const StrategyLog& log, double wall_s);

}  // namespace asr
