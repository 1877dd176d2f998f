#pragma once
// The seam every search strategy plugs into (docs/strategies.md): given what the episode has
// observed so far, a strategy returns its next action, a look or a stop with its answer. The
// episode (core/episode/episode.h) carries out each look on the robot and keeps the clock, the
// budget and the record; a strategy sees the episode read-only and no ground truth (nothing of
// core/scenario, where the constellations live, is reachable from here: a compile-time test,
// tests/core/episode/probes/, proves it).

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/episode/answer.h"
#include "core/episode/look.h"
#include "core/episode/run_report.h"

namespace asr {

class Episode;

struct Action {
  bool stop = false;
  Look look;      // when !stop
  Answer answer;  // when stop

  static Action lookAt(Look look) { return {false, std::move(look), {}}; }
  static Action stopWith(Answer answer) { return {true, {}, std::move(answer)}; }
};

// What a strategy logged of itself for run.json and log.jsonl: its states (each with its
// simulated and wall time) and transitions, and the wall time its observers (pictures,
// progress) took, which counts in no state.
struct StrategyLog {
  std::map<std::string, StateStats> states;
  std::vector<TransitionRecord> transitions;
  double observer_wall_s = 0;
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  // The next action. `episode` holds the robot's configuration, the map, the clock, the budget
  // and every look so far (the last one's result included).
  virtual Action next(const Episode& episode) = 0;
  // The strategy's answer so far: asked when the episode's budget ends it before it stopped.
  virtual Answer answerSoFar() const = 0;
  // Its log; a strategy without states logs nothing.
  virtual StrategyLog log() const { return {}; }
};

// Stops with `strategy`'s answer so far, stopped for `reason`.
inline Action stopWithAnswerSoFar(const Strategy& strategy, RunOutcome reason) {
  Answer answer = strategy.answerSoFar();
  answer.reason = reason;
  return Action::stopWith(std::move(answer));
}

// Stops with answerSoFar() when every object looked for was found: all_scenes_recognized or
// all_objects_found by everythingFoundOutcome (answer.h).
inline Action stopWithEverythingFound(const Strategy& strategy, double required_confidence) {
  Answer answer = strategy.answerSoFar();
  answer.reason = everythingFoundOutcome(answer.scenes, required_confidence);
  return Action::stopWith(std::move(answer));
}

}  // namespace asr
