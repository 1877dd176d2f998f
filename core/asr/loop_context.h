#pragma once
// What the states of one ASR run share and change (apart from what the run built once, its
// AsrModel, core/asr/asr_model.h): the episode they act in (read-only: the states think, the
// episode moves the robot), found objects, the instance buffer, the current cloud and NBV, the
// stored views and the transition log.

#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/asr/asr_loop.h"
#include "core/asr/asr_model.h"
#include "core/asr/detection_filter.h"
#include "core/asr/direct_search.h"
#include "core/asr/object_search.h"
#include "core/asr/presence_belief.h"
#include "core/asr/scene_instance_buffer.h"
#include "core/asr/state_machine.h"
#include "core/asr/viewport_memory.h"
#include "core/episode/detection_merge.h"
#include "core/episode/episode.h"
#include "core/episode/transition_log.h"
#include "core/ism/recognizer.h"
#include "core/ism/shortest_path_predictor.h"
#include "core/nbv/nbv_estimator.h"
#include "core/world/known_world.h"
#include "core/world/support_surfaces.h"

namespace asr {

struct WideningInstance {
  ism::SceneInstance instance;
  int step = 1;  // predicted with step * state_machine.prediction_orientation_error
};

struct LoopContext {
  // The run's state at its start: `model` (which must outlive it), every draw from `seed`.
  LoopContext(const AsrModel& model, const KnownWorld& world, std::uint64_t seed);

  const AsrModel& model;  // fixed for the run

  // ---- changing ----
  const Episode* episode = nullptr;  // the episode of the current AsrStrategy::next() call
  // The episode's floor map inflated by the robot's radius, for every NBV estimate: built once,
  // at the start (the map does not change during a run).
  std::shared_ptr<const OccupancyGrid> inflated_map;
  std::mt19937_64 rng;
  TransitionLog log;
  std::vector<Detection> found;           // every object found: its estimate
  std::vector<ObjectEstimate> estimates;  // per found entry: its merged detections
  std::vector<SceneSnapshot> scenes;      // best instance per scene, after the last recognition
  SceneInstanceBuffer buffer;
  // Instances searched at their narrower clouds, with the widening step to predict them at next
  // (FIFO, so every instance is searched at one step before any at the next).
  std::deque<WideningInstance> widening;
  double cloud_widened_by = 0;  // rad: the current cloud's widening (for the step pictures)
  ViewportMemory memory;
  ObjectSearch search;  // the OBJECT_SEARCH sub-machine's own state
  // Begun at NBV_CALCULATION, completed at SEARCH_DETECTION, sent after the recognition that
  // follows it (flushStep), dropped when the move fails.
  std::optional<StepRecord> pending_step;
  // The direct search's coverage of the support surfaces (when state_machine.direct_search is
  // on) and the view it chose last.
  std::optional<DirectSearch> direct;
  std::optional<DirectView> direct_view;
  // Per scene, the belief that it is present (core/asr/presence_belief.h): every look and every
  // recognition update it.
  PresenceBelief belief;
  int steps = 0;
  int nbv_estimates = 0;  // NBV_CALCULATION entries so far (AsrCallbacks::on_nbv_problem)
  std::string detail;     // the current state's note for the log

  // The episode (read-only): the robot's configuration, cameras and map, the clock, the views.
  const Episode& ep() const { return *episode; }
  // The run starts: the floor map is inflated for the NBV estimates.
  void start();
  // Adds detections of objects not found before to `found` and returns them; a detection
  // of an object found before is merged into its estimate when close to it
  // (core/episode/detection_merge.h).
  std::vector<Detection> addFound(const std::vector<Detection>& detections);
  // A detection of `types` ran at the robot's cameras: the view is stored (viewport memory), the
  // direct search's targets it saw are covered and the presence belief learns what it held.
  void recordView(const std::vector<TypeId>& types);
  // Whether scene `scene` is still sought: in the question and not decided (recognised, or
  // judged absent at state_machine.absence_probability).
  bool sought(int scene) const;
  // Every scene of the question is decided.
  bool questionAnswered() const;
  // The objects of the sought scenes not found yet, ascending.
  std::vector<ObjectId> soughtObjects() const;
  // Per surface sample, what a look there may still find of the sought scenes: their
  // unexplained prior mass (PresenceBelief::unexplained) times the sample count, so that a
  // scene's uniform share weighs as one uncovered target; for the direct search.
  std::vector<double> absenceBonus() const;
  // "type/id, type/id" of `detections`, for the log.
  std::string names(const std::vector<Detection>& detections) const;
  // "type, type" of `types`, for the log.
  std::string names(const std::vector<TypeId>& types) const;
  // The boxes of the objects found so far, which hide predictions behind them (empty unless
  // params.occlusion_by_found_objects).
  std::vector<OrientedBox> occluders() const;
  // Each scene snapshot's presence, asked and verdict from the belief, after it changed.
  void updateVerdicts();
  // "answered: S1 present (1), S2 absent (0.01)": the question's scenes, for the log.
  std::string answerNote() const;
  // Sends the pending step record, if any, with the current scene snapshots.
  void flushStep();
  // The end of a search detection (OBJECT_SEARCH's or DIRECT_SEARCH's): completes the pending
  // step record as recorded by `state`, notes what was searched, found and rejected, and sends
  // the step unless something new was found (then it goes after the recognition). Returns
  // FoundObjects or NoObjectsFound.
  Outcome finishDetection(State state, const std::vector<TypeId>& types, const DetectionResult& r,
                          const FilteredDetections& in_view, const std::vector<Detection>& added);
};

}  // namespace asr
