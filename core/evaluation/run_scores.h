#pragma once
// Scores of the runs of one variant against its reference runs (docs/evaluation.md, "Scores"):
// the oracle (core/strategies/oracle.cpp, the cheapest tour that detects every object, knowing
// where they stand) bounds the time from below, and coverage (core/strategies/coverage.cpp,
// the strongest search without relations) is the opponent.
//  - efficiency, in the manner of SPL (success weighted by path length, Anderson et al. 2018,
//    with time for length): S * T_oracle / max(T_oracle, T), S = 1 when the run found every
//    object; defined when the oracle found every object;
//  - views and time over coverage's: V / V_coverage and T / T_coverage, when coverage found
//    every object (a failed baseline is no yardstick) and took at least one view and second.

#include <vector>

#include "core/evaluation/run_record.h"

namespace asr::evaluation {

inline constexpr const char* kOracleStrategy = "oracle";
inline constexpr const char* kBaselineStrategy = "coverage";

// Fills the score fields of every placed record of `variant` (the records of one variant, one
// per strategy) from its oracle and coverage records, where the batch ran them.
void scoreVariant(std::vector<RunRecord>& variant);

}  // namespace asr::evaluation
