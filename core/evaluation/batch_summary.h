#pragma once
// The per-(family, magnitude, strategy) figures of a batch (docs/evaluation.md, "Metrics"):
// success rates with Wilson 95 % intervals, median and 90th percentile of views and simulated
// duration, the scores against the oracle and coverage (core/evaluation/run_scores.h) as medians
// with distribution-free 95 % intervals, how well each said which scenes are present (share of
// decisions right, Brier score, reliability table), and per strategy the magnitude where it
// breaks. Wall
// times are left out, so the summary of merged shards equals that of one unsharded run.

#include <optional>
#include <string>
#include <vector>

#include "core/evaluation/batch_statistics.h"
#include "core/evaluation/reliability.h"
#include "core/evaluation/run_record.h"

namespace asr::evaluation {

struct Spread {
  double median = 0.0;
  double p90 = 0.0;
};

// How well a cell's runs said which scenes are present (docs/evaluation.md, "Scene presence"),
// over the scenes of its placed runs.
struct PresenceSummary {
  int decisions = 0;                 // scenes decided, one per scene per placed run
  int right = 0;                     // of those, decided as the truth is
  Interval right_ci;                 // Wilson 95 %
  std::optional<double> brier_mean;  // the mean of the runs' Brier scores; nothing without runs
  MedianEstimate time_to_answer_s;   // the runs' simulated time when they stopped
  Reliability reliability;           // of every scene's p against its truth

  double rightRate() const { return decisions ? double(right) / decisions : 0.0; }
};

struct CellSummary {
  std::string family;
  double magnitude = 0.0;
  std::string strategy;
  int runs = 0;         // placed runs: what the rates are over
  int unplaceable = 0;  // variants that could not be placed (not in `runs`)
  int all_objects = 0;  // runs that found every object
  int all_scenes = 0;   // runs that recognised every scene
  Interval all_objects_ci, all_scenes_ci;
  Spread views, sim_time_s;                           // over the placed runs
  std::vector<std::pair<std::string, int>> outcomes;  // outcome name -> runs, by name
  // scene name -> placed runs that recognised it (RunRecord::recognised_scenes), by name: a
  // constellation holding one scene of several succeeds by its own
  std::vector<std::pair<std::string, int>> recognised_scenes;

  // Over the placed runs that have them (the oracle or coverage found every object there).
  MedianEstimate efficiency, views_vs_coverage, time_vs_coverage, oracle_time_s;
  std::optional<double> surfaces_seen_median;
  PresenceSummary presence;

  double allObjectsRate() const { return runs ? double(all_objects) / runs : 0.0; }
  double allScenesRate() const { return runs ? double(all_scenes) / runs : 0.0; }
};

// Where a strategy breaks: the lowest magnitude (of those run, with placed runs) at which it
// finds every object in less than kBreakingRate of the runs; nothing when it never does.
inline constexpr double kBreakingRate = 0.9;
struct BreakingPoint {
  std::string strategy;
  std::optional<double> magnitude;
};

struct BatchSummary {
  std::vector<CellSummary> cells;              // by magnitude (as given), then strategy (as given)
  std::vector<BreakingPoint> breaking_points;  // one per strategy, as given
};

// Summarises `records` for the magnitudes and strategies in the order given.
BatchSummary summarise(const std::vector<RunRecord>& records, const std::string& family,
                       const std::vector<double>& magnitudes,
                       const std::vector<std::string>& strategies);

}  // namespace asr::evaluation
