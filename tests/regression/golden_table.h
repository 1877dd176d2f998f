#pragma once
// The golden view-count table of tests/regression/view_counts.csv: one row per (scenario,
// constellation, strategy, seed) with the number of views, the objects found and the outcome.

#include <cstdint>
#include <string>
#include <vector>

namespace asr::regression {

struct GoldenRow {
  std::string scenario;  // the stem of scenarios/<scenario>.yaml, e.g. "C1"
  int constellation = 0;
  std::string strategy;  // "asr" or "us"
  std::uint64_t seed = 0;
  int views = 0;        // views at which detection ran
  int found = 0;        // objects found
  std::string outcome;  // outcomeName of the run
};

// The table's path in the source tree.
std::string goldenTablePath();

// Reads the table; '#' lines are comments, the first other line is the header. Throws
// std::runtime_error naming the line for a malformed row.
std::vector<GoldenRow> readGoldenTable(const std::string& path);

// The table as text (comment, header, rows), as readGoldenTable reads it.
std::string formatGoldenTable(const std::vector<GoldenRow>& rows);

}  // namespace asr::regression
