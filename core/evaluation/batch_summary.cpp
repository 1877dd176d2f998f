#include "core/evaluation/batch_summary.h"

#include <map>

namespace asr::evaluation {
namespace {

Spread spreadOf(const std::vector<double>& values) {
  return {quantile(values, 0.5), quantile(values, 0.9)};
}

const CellSummary* findCell(const BatchSummary& s, double magnitude, const std::string& strategy) {
  for (const CellSummary& c : s.cells)
    if (c.magnitude == magnitude && c.strategy == strategy) return &c;
  return nullptr;
}

}  // namespace

BatchSummary summarise(const std::vector<RunRecord>& records, const std::string& family,
                       const std::vector<double>& magnitudes,
                       const std::vector<std::string>& strategies) {
  BatchSummary out;
  for (double magnitude : magnitudes) {
    for (const std::string& strategy : strategies) {
      CellSummary cell;
      cell.family = family;
      cell.magnitude = magnitude;
      cell.strategy = strategy;
      std::vector<double> views, durations;
      std::map<std::string, int> outcomes, recognised;
      for (const RunRecord& r : records) {
        if (r.family != family || r.magnitude != magnitude || r.strategy != strategy) continue;
        ++outcomes[r.outcome];
        if (!r.placed()) {
          ++cell.unplaceable;
          continue;
        }
        ++cell.runs;
        cell.all_objects += r.allObjectsFound();
        cell.all_scenes += r.allScenesRecognised();
        for (const std::string& scene : r.recognised_scenes) ++recognised[scene];
        views.push_back(r.views);
        durations.push_back(r.sim_time_s);
      }
      cell.all_objects_ci = wilsonInterval(cell.all_objects, cell.runs);
      cell.all_scenes_ci = wilsonInterval(cell.all_scenes, cell.runs);
      cell.views = spreadOf(views);
      cell.sim_time_s = spreadOf(durations);
      cell.outcomes.assign(outcomes.begin(), outcomes.end());
      cell.recognised_scenes.assign(recognised.begin(), recognised.end());
      out.cells.push_back(std::move(cell));
    }
    const CellSummary* asr = findCell(out, magnitude, "asr");
    const CellSummary* us = findCell(out, magnitude, "us");
    if (asr && us && asr->runs > 0 && us->runs > 0 && asr->views.median > 0 &&
        asr->sim_time_s.median > 0) {
      out.ratios.push_back({family, magnitude, us->views.median / asr->views.median,
                            us->sim_time_s.median / asr->sim_time_s.median});
    }
  }
  return out;
}

}  // namespace asr::evaluation
