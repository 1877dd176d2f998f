#pragma once
// run.json and log.jsonl of `asr run` (docs/asr-loop.md, "Outputs"): the report of one search run
// as JSON, and every transition of its state machine as one JSON object per line. Angles in
// degrees, lengths in metres, times in seconds.

#include <cstdint>
#include <string>

#include "core/episode/run_report.h"
#include "core/scenario/simulation_parameters.h"

namespace asr::sim {

// The step pictures' time (sim::SnapshotTiming's figures; all zero without pictures).
struct PictureTiming {
  int steps = 0;
  double setup_s = 0;   // the renderer's set-up
  double render_s = 0;  // drawing and read-back, in the loop's observer and at the end
  double encode_s = 0;  // the PNG writer thread, beside the loop
  double wait_s = 0;    // waiting for that thread at the end
};

struct RunInfo {
  std::string scenario;
  int constellation = 0;
  std::string strategy;  // a name of the strategy registry (core/strategies/registry.h)
  bool oracle = false;   // the strategy saw ground truth (an oracle bound, not a search)
  std::uint64_t seed = 0;
  PictureTiming pictures;
  DetectionSimParams detection;  // the simulated detector's settings the run used
};

// Keys: scenario, constellation, strategy, oracle, seed, detection {profile, keys_off_profile}
// (core/scenario/detection_profile.h), outcome, views (count), found, scenes,
// sim_time_s, wall_time_s, distance_m, states {name: {count, avg_wall_s, avg_sim_s}},
// pictures {observers_wall_s, steps, setup_s, render_s, encode_s, wait_s}, transitions (count),
// view_log (one entry per view) and, when the run was scored against the ground truth, score
// {objects_total, objects_found, objects_misplaced, objects_false, scenes_complete}
// (core/episode/score.h). Pretty-printed. wall_time_s and the states' wall times are
// the algorithm's; observers_wall_s is the loop's time in its observers (drawing the steps,
// printing progress), counted in none of them.
std::string runReportJson(const RunReport& report, const RunInfo& info);

// One line per transition: index, state, machine, outcome, next, sim_time_s, wall_time_s,
// sim_duration_s, wall_duration_s, detail.
std::string transitionLogJsonl(const RunReport& report);

}  // namespace asr::sim
