#include "core/evaluation/run_scores.h"

#include <algorithm>

namespace asr::evaluation {
namespace {

const RunRecord* find(const std::vector<RunRecord>& records, const char* strategy) {
  for (const RunRecord& r : records)
    if (r.strategy == strategy && r.placed()) return &r;
  return nullptr;
}

}  // namespace

void scoreVariant(std::vector<RunRecord>& variant) {
  const RunRecord* oracle_run = find(variant, kOracleStrategy);
  const RunRecord* coverage_run = find(variant, kBaselineStrategy);
  // Copies: the records below are written while these are read.
  const std::optional<RunRecord> oracle =
      oracle_run && oracle_run->allObjectsFound() ? std::optional(*oracle_run) : std::nullopt;
  const std::optional<RunRecord> coverage = coverage_run && coverage_run->allObjectsFound() &&
                                                    coverage_run->views > 0 &&
                                                    coverage_run->sim_time_s >= 1.0
                                                ? std::optional(*coverage_run)
                                                : std::nullopt;
  for (RunRecord& r : variant) {
    if (!r.placed()) continue;
    if (oracle) {
      r.oracle_views = oracle->views;
      r.oracle_time_s = oracle->sim_time_s;
      const double t = std::max(oracle->sim_time_s, r.sim_time_s);
      r.efficiency = !r.allObjectsFound() ? 0.0 : t > 0 ? oracle->sim_time_s / t : 1.0;
    }
    if (coverage) {
      r.views_vs_coverage = static_cast<double>(r.views) / coverage->views;
      r.time_vs_coverage = r.sim_time_s / coverage->sim_time_s;
    }
  }
}

}  // namespace asr::evaluation
