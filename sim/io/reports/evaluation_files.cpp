#include "sim/io/reports/evaluation_files.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/strategies/registry.h"

namespace asr::sim {
namespace {

using Json = nlohmann::ordered_json;

std::string fixed(double v, int digits) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string percent(double rate) { return fixed(100.0 * rate, 0) + " %"; }

Json medianJson(const evaluation::MedianEstimate& e) {
  if (e.n == 0) return Json{{"runs", 0}};
  return Json{{"runs", e.n}, {"median", e.median}, {"ci95", {e.ci95.lo, e.ci95.hi}}};
}

Json reliabilityJson(const evaluation::Reliability& r) {
  Json bins = Json::array();
  for (const auto& b : r.bins)
    bins.push_back({{"lo", b.lo},
                    {"hi", b.hi},
                    {"count", b.count},
                    {"mean_predicted", b.count ? Json(b.mean_predicted) : Json(nullptr)},
                    {"observed_frequency", b.count ? Json(b.observed_frequency) : Json(nullptr)}});
  return Json{
      {"predictions", r.count}, {"ece", r.count ? Json(r.ece) : Json(nullptr)}, {"bins", bins}};
}

Json presenceJson(const evaluation::PresenceSummary& p) {
  return Json{{"scene_decisions", p.decisions},
              {"right", p.right},
              {"rate", p.rightRate()},
              {"wilson95", {p.right_ci.lo, p.right_ci.hi}},
              {"brier_mean", p.brier_mean ? Json(*p.brier_mean) : Json(nullptr)},
              {"time_to_answer_s", medianJson(p.time_to_answer_s)},
              {"reliability", reliabilityJson(p.reliability)}};
}

Json cellJson(const evaluation::CellSummary& c) {
  Json outcomes = Json::object(), recognised = Json::object();
  for (const auto& [name, n] : c.outcomes) outcomes[name] = n;
  for (const auto& [name, n] : c.recognised_scenes) recognised[name] = n;
  return Json{{"family", c.family},
              {"magnitude", c.magnitude},
              {"strategy", c.strategy},
              {"runs", c.runs},
              {"unplaceable", c.unplaceable},
              {"all_objects_found",
               {{"runs", c.all_objects},
                {"rate", c.allObjectsRate()},
                {"wilson95", {c.all_objects_ci.lo, c.all_objects_ci.hi}}}},
              {"all_scenes_recognised",
               {{"runs", c.all_scenes},
                {"rate", c.allScenesRate()},
                {"wilson95", {c.all_scenes_ci.lo, c.all_scenes_ci.hi}}}},
              {"views", {{"median", c.views.median}, {"p90", c.views.p90}}},
              {"sim_time_s", {{"median", c.sim_time_s.median}, {"p90", c.sim_time_s.p90}}},
              {"outcomes", outcomes},
              {"recognised_scenes", recognised},
              {"efficiency", medianJson(c.efficiency)},
              {"views_vs_coverage", medianJson(c.views_vs_coverage)},
              {"time_vs_coverage", medianJson(c.time_vs_coverage)},
              {"oracle_time_s", medianJson(c.oracle_time_s)},
              {"surfaces_seen_median",
               c.surfaces_seen_median ? Json(*c.surfaces_seen_median) : Json(nullptr)},
              {"presence", presenceJson(c.presence)}};
}

// "0.62 [0.55, 0.70]", or "-" for no runs.
std::string medianText(const evaluation::MedianEstimate& e, int digits) {
  if (e.n == 0) return "-";
  return fixed(e.median, digits) + " [" + fixed(e.ci95.lo, digits) + ", " +
         fixed(e.ci95.hi, digits) + "]";
}

// Optional fields of a run record: written when set, read when present.
template <typename T>
void putOptional(Json& j, const char* key, const std::optional<T>& value) {
  if (value) j[key] = *value;
}
template <typename T>
void getOptional(const Json& j, const char* key, std::optional<T>& value) {
  if (j.contains(key) && !j.at(key).is_null()) value = j.at(key).get<T>();
}

template <typename T>
T required(const Json& j, const char* key) {
  if (!j.contains(key)) throw std::invalid_argument(std::string("missing key '") + key + "'");
  return j.at(key).get<T>();
}

// The scene presence tables: per cell the decisions, Brier score, time to the answer and ECE,
// then per cell the non-empty bins of its reliability table.
void presenceMarkdown(std::ostringstream& md, const evaluation::BatchSummary& summary) {
  md << "\nScene presence (docs/evaluation.md, \"Scene presence\"): every scene of every placed "
        "run decided present when its predicted probability p >= 0.5 (p the strategy's belief, "
        "else 1 for a scene recognised completely at the required confidence and 0 otherwise); "
        "decisions right with Wilson 95 % intervals; the Brier score mean((p - truth)^2) "
        "averaged over the runs; the median time to the answer (simulated) with its "
        "distribution-free 95 % interval; ECE = sum_b (n_b / N) |mean p_b - frequency_b| over 10 "
        "equal bins of p.\n\n"
     << "| magnitude | strategy | decisions right | mean Brier | time to answer (s) | ECE |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& c : summary.cells) {
    const evaluation::PresenceSummary& p = c.presence;
    md << "| " << fixed(c.magnitude, 2) << " | " << c.strategy
       << (isOracle(c.strategy) ? " (oracle)" : "") << " | ";
    if (p.decisions == 0) {
      md << "- | - | - | - |\n";
      continue;
    }
    md << p.right << " / " << p.decisions << " = " << percent(p.rightRate()) << " ["
       << percent(p.right_ci.lo) << ", " << percent(p.right_ci.hi) << "] | "
       << (p.brier_mean ? fixed(*p.brier_mean, 3) : "-") << " | "
       << medianText(p.time_to_answer_s, 0) << " | " << fixed(p.reliability.ece, 3) << " |\n";
  }
  md << "\nReliability (bins of p with predictions: count, mean p, share present):\n\n"
     << "| magnitude | strategy | bin | count | mean p | share present |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& c : summary.cells)
    for (const auto& b : c.presence.reliability.bins) {
      if (b.count == 0) continue;
      md << "| " << fixed(c.magnitude, 2) << " | " << c.strategy << " | [" << fixed(b.lo, 1) << ", "
         << fixed(b.hi, 1) << (b.hi >= 1.0 ? "]" : ")") << " | " << b.count << " | "
         << fixed(b.mean_predicted, 3) << " | " << fixed(b.observed_frequency, 3) << " |\n";
    }
}

}  // namespace

bool BatchIdentity::sameBatch(const BatchIdentity& o, std::string& why) const {
  auto differs = [&](bool same, const char* what) {
    if (!same && why.empty()) why = std::string("the ") + what + " differ";
    return !same;
  };
  why.clear();
  differs(scenario_name == o.scenario_name, "scenario names");
  differs(scenario_hash == o.scenario_hash, "scenario files");
  differs(constellation == o.constellation, "constellations");
  differs(family == o.family, "families");
  differs(magnitudes == o.magnitudes, "magnitudes");
  differs(runs == o.runs, "run counts");
  differs(seed == o.seed, "seeds");
  differs(strategies == o.strategies, "strategies");
  differs(detection_profile == o.detection_profile &&
              detection_keys_off_profile == o.detection_keys_off_profile,
          "detection settings");
  return why.empty();
}

std::string contentHash(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : bytes) h = (h ^ ch) * 0x100000001b3ULL;
  char text[24];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string batchIdentityJson(const BatchIdentity& id) {
  const Json j{
      {"scenario", id.scenario},
      {"scenario_name", id.scenario_name},
      {"scenario_hash", id.scenario_hash},
      {"constellation", id.constellation},
      {"family", id.family},
      {"magnitudes", id.magnitudes},
      {"runs", id.runs},
      {"seed", id.seed},
      {"strategies", id.strategies},
      {"shard", evaluation::toString(id.shard)},
      {"detection",
       {{"profile", id.detection_profile}, {"keys_off_profile", id.detection_keys_off_profile}}}};
  return j.dump(2) + "\n";
}

BatchIdentity parseBatchIdentity(const std::string& text, const std::string& path) {
  try {
    const Json j = Json::parse(text);
    BatchIdentity id;
    id.scenario = required<std::string>(j, "scenario");
    id.scenario_name = required<std::string>(j, "scenario_name");
    id.scenario_hash = required<std::string>(j, "scenario_hash");
    id.constellation = required<int>(j, "constellation");
    id.family = required<std::string>(j, "family");
    id.magnitudes = required<std::vector<double>>(j, "magnitudes");
    id.runs = required<int>(j, "runs");
    id.seed = required<std::uint64_t>(j, "seed");
    id.strategies = required<std::vector<std::string>>(j, "strategies");
    id.shard = evaluation::parseShard(required<std::string>(j, "shard"));
    if (j.contains("detection")) {  // optional: written since detection profiles exist
      const Json& d = j.at("detection");
      id.detection_profile = required<std::string>(d, "profile");
      id.detection_keys_off_profile = required<std::vector<std::string>>(d, "keys_off_profile");
    }
    return id;
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": not a batch description (" + e.what() + ")");
  }
}

std::string runRecordLine(const evaluation::RunRecord& r) {
  Json j{{"family", r.family},
         {"magnitude", r.magnitude},
         {"variant", r.variant},
         {"seed", r.seed},
         {"strategy", r.strategy},
         {"oracle", isOracle(r.strategy)},
         {"outcome", r.outcome},
         {"views", r.views},
         {"objects_found", r.objects_found},
         {"objects_total", r.objects_total},
         {"scenes_complete", r.scenes_complete},
         {"scenes_total", r.scenes_total},
         {"sim_time_s", r.sim_time_s},
         {"wall_time_s", r.wall_time_s},
         {"start_object", r.start_object},
         {"note", r.note},
         {"recognised_scenes", r.recognised_scenes}};
  if (!r.scene_presence.empty()) {
    Json scenes = Json::array();
    for (const evaluation::ScenePresence& p : r.scene_presence)
      scenes.push_back({{"scene", p.scene},
                        {"present", p.present},
                        {"p", p.predicted},
                        {"p_from", p.from_strategy ? "strategy" : "answer"},
                        {"decided_present", p.decidedPresent()},
                        {"right", p.right()}});
    j["scene_presence"] = scenes;
    j["brier"] = *evaluation::brierScore(r.scene_presence);
  }
  putOptional(j, "surfaces_seen", r.surfaces_seen);
  putOptional(j, "oracle_views", r.oracle_views);
  putOptional(j, "oracle_time_s", r.oracle_time_s);
  putOptional(j, "efficiency", r.efficiency);
  putOptional(j, "views_vs_coverage", r.views_vs_coverage);
  putOptional(j, "time_vs_coverage", r.time_vs_coverage);
  return j.dump() + "\n";
}

evaluation::RunRecord parseRunRecordLine(const std::string& line) {
  try {
    const Json j = Json::parse(line);
    evaluation::RunRecord r;
    r.family = required<std::string>(j, "family");
    r.magnitude = required<double>(j, "magnitude");
    r.variant = required<int>(j, "variant");
    r.seed = required<std::uint64_t>(j, "seed");
    r.strategy = required<std::string>(j, "strategy");
    r.outcome = required<std::string>(j, "outcome");
    r.views = required<int>(j, "views");
    r.objects_found = required<int>(j, "objects_found");
    r.objects_total = required<int>(j, "objects_total");
    r.scenes_complete = required<int>(j, "scenes_complete");
    r.scenes_total = required<int>(j, "scenes_total");
    r.sim_time_s = required<double>(j, "sim_time_s");
    r.wall_time_s = required<double>(j, "wall_time_s");
    r.start_object = required<std::string>(j, "start_object");
    r.note = required<std::string>(j, "note");
    // optional: runs.jsonl files written before the field keep resuming
    if (j.contains("recognised_scenes"))
      r.recognised_scenes = j.at("recognised_scenes").get<std::vector<std::string>>();
    // optional too; decided_present, right and brier follow from these
    if (j.contains("scene_presence")) {
      for (const Json& p : j.at("scene_presence")) {
        const std::string from = required<std::string>(p, "p_from");
        if (from != "strategy" && from != "answer")
          throw std::invalid_argument("p_from must be strategy or answer, got " + from);
        r.scene_presence.push_back({required<std::string>(p, "scene"), required<bool>(p, "present"),
                                    required<double>(p, "p"), from == "strategy"});
      }
    }
    getOptional(j, "surfaces_seen", r.surfaces_seen);
    getOptional(j, "oracle_views", r.oracle_views);
    getOptional(j, "oracle_time_s", r.oracle_time_s);
    getOptional(j, "efficiency", r.efficiency);
    getOptional(j, "views_vs_coverage", r.views_vs_coverage);
    getOptional(j, "time_vs_coverage", r.time_vs_coverage);
    return r;
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("not a run record: ") + e.what());
  }
}

std::string summaryJson(const BatchIdentity& id, const evaluation::BatchSummary& summary) {
  Json cells = Json::array();
  for (const auto& c : summary.cells) cells.push_back(cellJson(c));
  Json breaking = Json::array();
  for (const auto& b : summary.breaking_points)
    breaking.push_back({{"strategy", b.strategy},
                        {"oracle", isOracle(b.strategy)},
                        {"below_90_percent_at", b.magnitude ? Json(*b.magnitude) : Json(nullptr)}});
  BatchIdentity whole = id;
  whole.shard = {};  // a summary describes runs, not how they were split
  const Json j{{"batch", Json::parse(batchIdentityJson(whole))},
               {"cells", cells},
               {"breaking_points", breaking}};
  return j.dump(2) + "\n";
}

std::string reportMarkdown(const BatchIdentity& id, const evaluation::BatchSummary& summary) {
  std::ostringstream md;
  md << "# Batch evaluation: " << id.scenario_name << ", constellation " << id.constellation
     << ", family " << id.family << "\n\n";
  md << "Scenario `" << id.scenario << "` (hash " << id.scenario_hash << "), " << id.runs
     << " variants per magnitude, seed " << id.seed << ", detection profile `"
     << id.detection_profile << "`";
  for (std::size_t i = 0; i < id.detection_keys_off_profile.size(); ++i)
    md << (i ? ", " : " with the scenario's own ") << "`" << id.detection_keys_off_profile[i]
       << "`";
  md << " (docs/simulator.md, \"Detection profiles\"). Rates are over placed variants, with "
     << "Wilson 95 % intervals; views and durations (simulated) over the same runs "
     << "(docs/evaluation.md, \"Reading the report\").\n\n";
  md << "| magnitude | strategy | runs | unplaceable | all objects found | all scenes recognised "
        "| views median / p90 | duration median / p90 (s) |\n";
  md << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : summary.cells) {
    md << "| " << fixed(c.magnitude, 2) << " | " << c.strategy
       << (isOracle(c.strategy) ? " (oracle: a lower bound that saw the ground truth)" : "")
       << " | " << c.runs << " | " << c.unplaceable << " | " << percent(c.allObjectsRate())
       << " [" + percent(c.all_objects_ci.lo) + ", " + percent(c.all_objects_ci.hi) + "]"
       << " | " << percent(c.allScenesRate()) << " [" << percent(c.all_scenes_ci.lo) << ", "
       << percent(c.all_scenes_ci.hi) << "] | " << fixed(c.views.median, 1) << " / "
       << fixed(c.views.p90, 1) << " | " << fixed(c.sim_time_s.median, 0) << " / "
       << fixed(c.sim_time_s.p90, 0) << " |\n";
  }
  md << "\nScores (medians with distribution-free 95 % intervals; docs/evaluation.md, "
        "\"Scores\"): efficiency = success x oracle time / max(oracle time, time), over the "
        "runs whose oracle found every object; views and time over coverage's, over the runs "
        "whose coverage run found every object; `-`: no such run.\n\n"
     << "| magnitude | strategy | efficiency | views / coverage | time / coverage | oracle time "
        "(s) | surfaces seen |\n|---|---|---|---|---|---|---|\n";
  for (const auto& c : summary.cells)
    md << "| " << fixed(c.magnitude, 2) << " | " << c.strategy
       << (isOracle(c.strategy) ? " (oracle)" : "") << " | " << medianText(c.efficiency, 2) << " | "
       << medianText(c.views_vs_coverage, 2) << " | " << medianText(c.time_vs_coverage, 2) << " | "
       << medianText(c.oracle_time_s, 0) << " | "
       << (c.surfaces_seen_median ? percent(*c.surfaces_seen_median) : "-") << " |\n";
  md << "\nWhere each strategy breaks (the lowest magnitude run at which it finds every object "
        "in less than 90 % of the runs):\n\n| strategy | below 90 % at |\n|---|---|\n";
  for (const auto& b : summary.breaking_points)
    md << "| " << b.strategy << (isOracle(b.strategy) ? " (oracle)" : "") << " | "
       << (b.magnitude ? "magnitude " + fixed(*b.magnitude, 2) : "not within the magnitudes run")
       << " |\n";
  md << "\nOutcomes:\n\n| magnitude | strategy | outcomes |\n|---|---|---|\n";
  for (const auto& c : summary.cells) {
    md << "| " << fixed(c.magnitude, 2) << " | " << c.strategy << " | ";
    for (std::size_t i = 0; i < c.outcomes.size(); ++i)
      md << (i ? ", " : "") << c.outcomes[i].first << " " << c.outcomes[i].second;
    md << " |\n";
  }
  md << "\nScenes recognised (complete, at the required confidence; runs):\n\n"
     << "| magnitude | strategy | scenes |\n|---|---|---|\n";
  for (const auto& c : summary.cells) {
    md << "| " << fixed(c.magnitude, 2) << " | " << c.strategy << " | ";
    for (std::size_t i = 0; i < c.recognised_scenes.size(); ++i)
      md << (i ? ", " : "") << c.recognised_scenes[i].first << " " << c.recognised_scenes[i].second
         << " / " << c.runs;
    md << " |\n";
  }
  presenceMarkdown(md, summary);
  return md.str();
}

}  // namespace asr::sim
