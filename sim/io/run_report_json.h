#pragma once
// run.json and log.jsonl of `asr run` (docs/asr-loop.md, "Outputs"): the report of one search run
// as JSON, and every transition of its state machine as one JSON object per line. Angles in
// degrees, lengths in metres, times in seconds.

#include <cstdint>
#include <string>

#include "core/asr/run_report.h"

namespace asr::sim {

struct RunInfo {
  std::string scenario;
  int constellation = 0;
  std::string strategy;  // "asr" or "us"
  std::uint64_t seed = 0;
};

// Keys: scenario, constellation, strategy, seed, outcome, views (count), found, scenes,
// sim_time_s, wall_time_s, distance_m, states {name: {count, avg_wall_s, avg_sim_s}},
// transitions (count) and view_log (one entry per view). Pretty-printed.
std::string runReportJson(const RunReport& report, const RunInfo& info);

// One line per transition: index, state, machine, outcome, next, sim_time_s, wall_time_s,
// sim_duration_s, wall_duration_s, detail.
std::string transitionLogJsonl(const RunReport& report);

}  // namespace asr::sim
