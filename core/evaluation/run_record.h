#pragma once
// One run of a batch evaluation (docs/evaluation.md, "runs.jsonl"): a variant searched by one
// strategy, and what came of it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/evaluation/scene_presence.h"

namespace asr::evaluation {

// The outcome of a variant that could not be placed (no free start, no placement of its objects).
inline constexpr const char* kUnplaceable = "unplaceable";

struct RunRecord {
  std::string family;      // emplacement_family.h names
  double magnitude = 0.0;  // the scale factor on the family's defaults
  int variant = 0;         // 0-based index within (family, magnitude)
  std::uint64_t seed = 0;  // of the variant's draws and of the run (variantSeed)
  std::string strategy;    // a name of the strategy registry (core/strategies/registry.h)
  std::string outcome;     // a RunOutcome name (core/episode/run_outcome.h) or kUnplaceable
  int views = 0;           // detections run
  int objects_found = 0;
  int objects_total = 0;
  int scenes_complete = 0;
  int scenes_total = 0;
  double sim_time_s = 0.0;   // simulated duration of the search
  double wall_time_s = 0.0;  // wall time of the search alone (not the variant's set-up)
  std::string start_object;  // "type/id" the start was drawn in front of; empty if unplaced
  std::string note;          // why a variant is unplaceable; the rotated group for rotate
  // The scenes recognised completely with at least the required confidence, in model order: a
  // constellation that holds one scene of several (one made from a recording) succeeds by its own.
  std::vector<std::string> recognised_scenes;
  // Every scene of the scenario, present or not, against the run's presence prediction
  // (scene_presence.h); empty if unplaced. The time to the answer is sim_time_s.
  std::vector<ScenePresence> scene_presence;
  // The share of the support surfaces the run's views saw (RunReport::surfaces_seen).
  std::optional<double> surfaces_seen;
  // Scores against the variant's reference runs (core/evaluation/run_scores.h), when the batch
  // ran them: the oracle's views and time, the efficiency, and views and time over coverage's.
  std::optional<int> oracle_views;
  std::optional<double> oracle_time_s;
  std::optional<double> efficiency;
  std::optional<double> views_vs_coverage;
  std::optional<double> time_vs_coverage;

  bool placed() const { return outcome != kUnplaceable; }
  bool allObjectsFound() const { return placed() && objects_found == objects_total; }
  bool allScenesRecognised() const { return placed() && scenes_complete == scenes_total; }
};

}  // namespace asr::evaluation
