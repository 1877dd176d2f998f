#pragma once
// What one search run (ASR loop or uninformed search) reports: the outcome, the views, what was
// found, the recognised scenes, the time spent per state (simulated and wall) and every
// transition. Filled by core/asr; written as run.json / log.jsonl by sim/io.

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/episode/answer.h"
#include "core/episode/robot_interface.h"
#include "core/episode/run_outcome.h"
#include "core/episode/score.h"

namespace asr {

// One transition of the state machine, as logged to log.jsonl.
struct TransitionRecord {
  std::string state;           // e.g. "NBV_CALCULATION"
  std::string machine;         // "ASR" (top level) or "OBJECT_SEARCH" (the sub-machine)
  std::string outcome;         // e.g. "found_next_best_view"
  std::string next;            // the next state, or the terminal outcome
  double sim_time_s = 0;       // simulated time when the state finished, since the run's start
  double wall_time_s = 0;      // wall time when the state finished, since the run's start,
                               // without the observers' (RunReport::observer_wall_s)
  double sim_duration_s = 0;   // simulated time spent in the state
  double wall_duration_s = 0;  // wall time spent in the state
  std::string detail;          // a short human-readable note (objects searched, utility, ...)
};

struct StateStats {
  int count = 0;
  double total_wall_s = 0;
  double total_sim_s = 0;
};

// The best instance of one scene at the end of the run.
struct SceneResult {
  std::string name;
  double confidence = 0;
  bool complete = false;
  std::optional<double> presence;       // the strategy's belief that the scene is present, if any
  bool asked = true;                    // in the run's question
  std::optional<SceneVerdict> verdict;  // present, absent or undecided, if the strategy says
};

// One view at which detection ran.
struct ViewRecord {
  RobotConfiguration goal;     // what the strategy asked for
  RobotConfiguration reached;  // where the robot ended up
  std::vector<TypeId> searched_types;
  std::vector<Detection> detections;
  double sim_time_s = 0;     // when the detection finished
  std::size_t path_end = 0;  // the points of RunReport::path_W driven to get here
};

struct RunReport {
  std::shared_ptr<const IdentityCatalogue> catalogue;  // names every type and object below
  RunOutcome outcome = RunOutcome::PredictionsExhausted;
  std::vector<ViewRecord> views;    // views.size() is "views" of run.json
  std::vector<Detection> found;     // every object found: its estimate, repeated detections merged
  std::vector<SceneResult> scenes;  // one per scene model, by name
  double sim_time_s = 0;
  double wall_time_s = 0;      // the algorithm's: without observer_wall_s
  double observer_wall_s = 0;  // in the observers (pictures, progress): in no state's wall time
  double distance_m = 0;       // travelled by the base
  // The base positions driven (x, y, m), the start first: the episode's path (Episode::path()).
  std::vector<Eigen::Vector2d> path_W;
  std::map<std::string, StateStats> states;  // by state name
  std::vector<TransitionRecord> transitions;
  // The answer against the ground truth (core/episode/score.h), when the driver had it.
  std::optional<Score> score;
  // The share of the support surfaces' sample points some detection's view pair saw
  // (core/asr/surface_coverage.h, seenSampleFraction), when the driver measured it.
  std::optional<double> surfaces_seen;
};

}  // namespace asr
