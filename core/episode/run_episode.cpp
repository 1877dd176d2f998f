#include "core/episode/run_episode.h"

#include <chrono>
#include <stdexcept>
#include <utility>

namespace asr {

RunReport runEpisode(Episode& episode, Strategy& strategy,
                     const std::function<void()>& before_action) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!episode.ended()) {
    if (before_action) before_action();
    Action action = strategy.next(episode);
    if (action.stop)
      episode.stop(std::move(action.answer));
    else if (!episode.look(std::move(action.look)))
      episode.setAnswer(strategy.answerSoFar());
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return reportOf(episode, strategy.log(), wall_s);
}

RunReport reportOf(const Episode& episode, const StrategyLog& log, double wall_s) {
  if (!episode.ended() || !episode.answer())
    throw std::logic_error("reportOf: the episode has not ended with an answer");
  RunReport report;
  report.catalogue = episode.sharedCatalogue();
  report.outcome = *episode.outcome();
  for (const LookResult& l : episode.looks()) {
    if (!l.detected) continue;
    report.views.push_back({l.look.goal.value_or(l.before), l.reached, l.look.types,
                            l.detection.detections, l.time_after_detection_s, l.path_end});
  }
  const Answer& answer = *episode.answer();
  report.found = answer.found;
  for (const SceneAnswer& s : answer.scenes)
    report.scenes.push_back({s.name, s.confidence, s.complete, s.presence, s.asked, s.verdict});
  report.sim_time_s = episode.time();
  report.wall_time_s = wall_s - log.observer_wall_s;
  report.observer_wall_s = log.observer_wall_s;
  report.distance_m = episode.distance();
  report.path_W = episode.path();
  report.states = log.states;
  report.transitions = log.transitions;
  return report;
}

}  // namespace asr
