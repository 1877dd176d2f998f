#pragma once
// The per-(family, magnitude, strategy) figures of a batch (docs/evaluation.md, "Metrics"):
// success rates with Wilson 95 % intervals, median and 90th percentile of views and simulated
// duration, and the US/ASR ratios where both strategies ran. Wall times are left out, so the
// summary of merged shards equals that of one unsharded run.

#include <optional>
#include <string>
#include <vector>

#include "core/evaluation/batch_statistics.h"
#include "core/evaluation/run_record.h"

namespace asr::evaluation {

struct Spread {
  double median = 0.0;
  double p90 = 0.0;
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

  double allObjectsRate() const { return runs ? double(all_objects) / runs : 0.0; }
  double allScenesRate() const { return runs ? double(all_scenes) / runs : 0.0; }
};

// US over ASR at one (family, magnitude): median views and median simulated duration.
struct StrategyRatio {
  std::string family;
  double magnitude = 0.0;
  double views = 0.0;
  double sim_time = 0.0;
};

struct BatchSummary {
  std::vector<CellSummary> cells;  // by magnitude (as given), then strategy (as given)
  std::vector<StrategyRatio> ratios;
};

// Summarises `records` for the magnitudes and strategies in the order given.
BatchSummary summarise(const std::vector<RunRecord>& records, const std::string& family,
                       const std::vector<double>& magnitudes,
                       const std::vector<std::string>& strategies);

}  // namespace asr::evaluation
