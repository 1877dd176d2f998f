#pragma once
// The paper's evaluation tables from our runs (`asr experiments`, docs/asr-loop.md,
// "Experiments"): Table I (views and duration of US and ASR in C1 constellation 1 and C2
// constellation 3), Tables II and III (number and average runtime of ASR's steps SCE REC,
// POS PRE, NBV CAL, MOVE TO VIEW, OBJ DET in those two runs, and of the paper's loop's), each
// beside the paper's own numbers (Sec. VII-D), asr, asr-paper and the paper side by side per
// constellation, every run's scores against the oracle and coverage (core/evaluation/
// run_scores.h) where they ran, and every run of every constellation. As Markdown and CSV.
//
// Duration and runtime are what a real robot would take: the simulated time of its actions
// (driving, PTU, detection) plus the wall time of the computations, which the robot waits for.

#include <cstdint>
#include <string>
#include <vector>

#include "core/episode/run_report.h"
#include "core/evaluation/scene_presence.h"

namespace asr::sim {

struct ExperimentRun {
  std::string scenario;  // e.g. "C1"
  int constellation = 0;
  std::string strategy;  // a name of the strategy registry
  std::uint64_t seed = 0;
  int objects = 0;  // objects the scene models search
  RunReport report;
  std::string detection = "ideal";  // the detector's profile (core/scenario/detection_profile.h)
  // Every scene against the constellation's present scenes (core/evaluation/scene_presence.h).
  std::vector<evaluation::ScenePresence> scene_presence{};
};

struct ExperimentTables {
  std::string markdown;    // every table, with the paper's numbers beside ours
  std::string table1_csv;  // one row per column of Table I
  std::string table2_csv;  // one row per step of Table II (C1, constellation 1)
  std::string table3_csv;  // one row per step of Table III (C2, constellation 3)
  std::string loops_csv;   // one row per constellation with asr and asr-paper runs
  std::string scores_csv;  // one row per run of a constellation whose oracle ran
  std::string runs_csv;    // one row per run, with its scene presence decisions and Brier score
  std::string steps_csv;   // one row per (run, state)
};

// Throws std::invalid_argument when a run the paper's tables need (C1 constellation 1 and C2
// constellation 3, each with asr and us) is missing.
ExperimentTables experimentTables(const std::vector<ExperimentRun>& runs);

}  // namespace asr::sim
