#pragma once
// What one search run (ASR loop or uninformed search) reports: the outcome, the views, what was
// found, the recognised scenes, the time spent per state (simulated and wall) and every
// transition. Filled by core/asr; written as run.json / log.jsonl by sim/io.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/asr/robot_interface.h"

namespace asr {

// The closed set of terminal outcomes (docs/asr-loop.md).
enum class RunOutcome {
  AllScenesRecognized,   // every scene has a complete instance (or all objects were found)
  PredictionsExhausted,  // no scene instance left whose predictions could be searched
  ViewLimit,             // state_machine.max_views views reached
  TimeLimit,             // state_machine.time_limit_s of simulated time reached
  NothingDetected,       // the first detection at the start found nothing
  ViewsExhausted,        // uninformed search: every view of its tour was visited
  SurfacesCovered,       // ASR's direct search: no view adds enough uncovered surface targets
};

// "all_scenes_recognized", "predictions_exhausted", ... (snake case, stable: used in files).
const char* outcomeName(RunOutcome outcome);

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
};

// One view at which detection ran.
struct ViewRecord {
  RobotConfiguration goal;     // what the strategy asked for
  RobotConfiguration reached;  // where the robot ended up
  std::vector<TypeId> searched_types;
  std::vector<Detection> detections;
  double sim_time_s = 0;  // when the detection finished
};

struct RunReport {
  std::shared_ptr<const IdentityCatalogue> catalogue;  // names every type and object below
  RunOutcome outcome = RunOutcome::PredictionsExhausted;
  std::vector<ViewRecord> views;    // views.size() is "views" of run.json
  std::vector<Detection> found;     // every object found, first detection of each
  std::vector<SceneResult> scenes;  // one per scene model, by name
  double sim_time_s = 0;
  double wall_time_s = 0;      // the algorithm's: without observer_wall_s
  double observer_wall_s = 0;  // in the observers (pictures, progress): in no state's wall time
  double distance_m = 0;       // travelled by the base
  std::map<std::string, StateStats> states;  // by state name
  std::vector<TransitionRecord> transitions;
};

}  // namespace asr
