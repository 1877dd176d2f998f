#include "core/evaluation/batch_summary.h"

#include <algorithm>
#include <map>

namespace asr::evaluation {
namespace {

Spread spreadOf(const std::vector<double>& values) {
  return {quantile(values, 0.5), quantile(values, 0.9)};
}

PresenceSummary presenceOf(const std::vector<const RunRecord*>& placed) {
  PresenceSummary out;
  std::vector<double> times;
  std::vector<Prediction> predictions;
  double brier_sum = 0.0;
  int brier_runs = 0;
  for (const RunRecord* r : placed) {
    times.push_back(r->sim_time_s);
    for (const ScenePresence& p : r->scene_presence) {
      ++out.decisions;
      out.right += p.right();
      predictions.push_back({p.predicted, p.present});
    }
    if (const auto brier = brierScore(r->scene_presence)) {
      brier_sum += *brier;
      ++brier_runs;
    }
  }
  out.right_ci = wilsonInterval(out.right, out.decisions);
  if (brier_runs > 0) out.brier_mean = brier_sum / brier_runs;
  out.time_to_answer_s = medianEstimate(times);
  out.reliability = reliabilityOf(predictions);
  return out;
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
      std::vector<double> views, durations, efficiency, views_rel, time_rel, oracle_time, seen;
      std::map<std::string, int> outcomes, recognised;
      std::vector<const RunRecord*> placed;
      for (const RunRecord& r : records) {
        if (r.family != family || r.magnitude != magnitude || r.strategy != strategy) continue;
        ++outcomes[r.outcome];
        if (!r.placed()) {
          ++cell.unplaceable;
          continue;
        }
        ++cell.runs;
        placed.push_back(&r);
        cell.all_objects += r.allObjectsFound();
        cell.all_scenes += r.allScenesRecognised();
        for (const std::string& scene : r.recognised_scenes) ++recognised[scene];
        views.push_back(r.views);
        durations.push_back(r.sim_time_s);
        if (r.efficiency) efficiency.push_back(*r.efficiency);
        if (r.views_vs_coverage) views_rel.push_back(*r.views_vs_coverage);
        if (r.time_vs_coverage) time_rel.push_back(*r.time_vs_coverage);
        if (r.oracle_time_s) oracle_time.push_back(*r.oracle_time_s);
        if (r.surfaces_seen) seen.push_back(*r.surfaces_seen);
      }
      cell.efficiency = medianEstimate(efficiency);
      cell.views_vs_coverage = medianEstimate(views_rel);
      cell.time_vs_coverage = medianEstimate(time_rel);
      cell.oracle_time_s = medianEstimate(oracle_time);
      if (!seen.empty()) cell.surfaces_seen_median = quantile(seen, 0.5);
      cell.presence = presenceOf(placed);
      cell.all_objects_ci = wilsonInterval(cell.all_objects, cell.runs);
      cell.all_scenes_ci = wilsonInterval(cell.all_scenes, cell.runs);
      cell.views = spreadOf(views);
      cell.sim_time_s = spreadOf(durations);
      cell.outcomes.assign(outcomes.begin(), outcomes.end());
      cell.recognised_scenes.assign(recognised.begin(), recognised.end());
      out.cells.push_back(std::move(cell));
    }
  }
  std::vector<double> ascending = magnitudes;
  std::sort(ascending.begin(), ascending.end());
  for (const std::string& strategy : strategies) {
    BreakingPoint point{strategy, std::nullopt};
    for (const double magnitude : ascending) {
      const CellSummary* c = findCell(out, magnitude, strategy);
      if (c && c->runs > 0 && c->allObjectsRate() < kBreakingRate) {
        point.magnitude = magnitude;
        break;
      }
    }
    out.breaking_points.push_back(point);
  }
  return out;
}

}  // namespace asr::evaluation
