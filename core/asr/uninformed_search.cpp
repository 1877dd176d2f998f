#include "core/asr/uninformed_search.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "core/ism/recognizer.h"

namespace asr {
namespace {

// Every leaf object of every scene model.
std::set<ObjectId> searchedObjects(const ism::SceneModelSet& models,
                                   const IdentityCatalogue& catalogue) {
  std::set<ObjectId> out;
  for (const ism::IsmTree& tree : models.scenes)
    for (const ism::Ism& ism : tree.isms)
      for (const ism::IsmMember& m : ism.members)
        if (!m.isChildIsm()) out.insert(catalogue.objectOfModel(m.object));
  return out;
}

// The types of `objects`, in id (= name) order.
std::vector<TypeId> typesOf(const std::set<ObjectId>& objects, const IdentityCatalogue& catalogue) {
  std::set<TypeId> types;
  for (const ObjectId o : objects) types.insert(catalogue.typeOf(o));
  return {types.begin(), types.end()};
}

// The best instance of every scene model (in model order) recognised from `found`.
std::vector<SceneResult> bestScenes(const ism::SceneModelSet& models,
                                    const IdentityCatalogue& catalogue,
                                    const ism::Recognizer& recognizer,
                                    const std::vector<Detection>& found) {
  std::vector<ism::Observation> input;
  for (const Detection& d : found)
    if (const auto key = catalogue.modelKeyOf(d.object))
      input.push_back({key->type, key->instance, d.X_WO, 1.0});
  const std::vector<ism::SceneInstance> instances = recognizer.recognize(input);
  std::vector<SceneResult> out;
  for (std::size_t s = 0; s < models.scenes.size(); ++s) {
    SceneResult r{models.scenes[s].scene_name, 0.0, false};
    const auto best = std::find_if(instances.begin(), instances.end(),
                                   [&](const auto& i) { return i.scene == static_cast<int>(s); });
    if (best != instances.end()) r = {r.name, best->confidence, best->missing.empty()};
    out.push_back(r);
  }
  return out;
}

// Transitions with simulated (robot clock) and wall time since the run's start, and per-state sums;
// the observer runs off the wall clock, as in the ASR loop (TransitionLog::offClock).
class UsLog {
 public:
  UsLog(const RobotInterface& robot, const std::function<void(const TransitionRecord&)>& observer)
      : robot_(robot),
        observer_(observer),
        sim_start_(robot.time()),
        wall_start_(std::chrono::steady_clock::now()) {}

  double simNow() const { return robot_.time() - sim_start_; }
  double wallNow() const { return secondsSince(wall_start_) - observer_wall_s_; }
  double observerWall() const { return observer_wall_s_; }
  void enter() { sim_entered_ = simNow(), wall_entered_ = wallNow(); }
  void leave(const char* state, const char* outcome, std::string next, std::string detail,
             RunReport& report) {
    TransitionRecord r;
    r.state = state;
    r.machine = "US";
    r.outcome = outcome;
    r.next = std::move(next);
    r.sim_time_s = simNow();
    r.wall_time_s = wallNow();
    r.sim_duration_s = r.sim_time_s - sim_entered_;
    r.wall_duration_s = r.wall_time_s - wall_entered_;
    r.detail = std::move(detail);
    StateStats& s = report.states[r.state];
    ++s.count;
    s.total_sim_s += r.sim_duration_s;
    s.total_wall_s += r.wall_duration_s;
    report.transitions.push_back(std::move(r));
    if (!observer_) return;
    const auto t0 = std::chrono::steady_clock::now();
    observer_(report.transitions.back());
    observer_wall_s_ += secondsSince(t0);
  }

 private:
  const RobotInterface& robot_;
  const std::function<void(const TransitionRecord&)>& observer_;
  double sim_start_;
  std::chrono::steady_clock::time_point wall_start_;
  double sim_entered_ = 0, wall_entered_ = 0;
  double observer_wall_s_ = 0;

  static double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ",") + s;
  return out;
}

}  // namespace

RunReport runUninformedSearch(RobotInterface& robot,
                              std::shared_ptr<const IdentityCatalogue> catalogue,
                              const Scenario& scenario, const ism::SceneModelSet& models,
                              const AsrParameters& asr_params,
                              const UninformedSearchParams& us_params,
                              const std::function<void(const TransitionRecord&)>& on_transition) {
  throwIfInvalid(us_params.validate(), "uninformed search");
  const ism::Recognizer recognizer(models, asr_params.recognition);
  RunReport report;
  report.catalogue = catalogue;
  const IdentityCatalogue& ids = *catalogue;
  UsLog log(robot, on_transition);
  std::set<ObjectId> missing = searchedObjects(models, ids);

  log.enter();
  const RobotConfiguration start = robot.configuration();
  const UninformedTour tour =
      planUninformedTour(scenario, robot.occupancyGrid(), {start.x, start.y}, us_params);
  std::size_t stop = 0, view = 0;  // the next view to visit
  std::optional<RunOutcome> end;
  // Decides what follows the current state: the next view, or the final recognition.
  const auto next = [&]() -> std::string {
    if (missing.empty())
      end = RunOutcome::AllScenesRecognized;
    else if (stop >= tour.stops.size())
      end = RunOutcome::ViewsExhausted;
    else if (static_cast<int>(report.views.size()) >= us_params.max_views)
      end = RunOutcome::ViewLimit;
    else if (log.simNow() >= asr_params.time_limit_s)
      end = RunOutcome::TimeLimit;
    return end ? "SCENE_RECOGNITION" : "MOVE_TO_VIEW";
  };
  {
    std::ostringstream d;
    std::size_t views = 0;
    for (const TourStop& s : tour.stops) views += s.views.size();
    d << tour.stops.size() << " stops, " << views << " views; " << tour.covered_samples << " of "
      << tour.surface_samples << " surface samples seen, " << tour.covered_targets
      << " (sample, side) targets";
    log.leave("US_TOUR_PLANNING", "planned_tour", next(), d.str(), report);
  }

  RobotConfiguration base = start;  // where the robot stands after the last move
  while (!end) {
    const TourStop& s = tour.stops[stop];
    const PanTilt& v = s.views[view];
    // The first view of a stop drives there; the others only turn the PTU at the reached base.
    RobotConfiguration goal = view == 0
                                  ? RobotConfiguration{s.x, s.y, s.heading, v.pan, v.tilt}
                                  : RobotConfiguration{base.x, base.y, base.heading, v.pan, v.tilt};
    log.enter();
    const MoveResult move = robot.moveTo(goal);
    report.distance_m += move.distance_m;
    base = move.reached;
    if (move.status != MoveStatus::Reached) {
      ++stop, view = 0;  // the rest of this stop's views are skipped
      log.leave("MOVE_TO_VIEW", "move_failed", next(), move.message, report);
      continue;
    }
    log.leave("MOVE_TO_VIEW", "reached", "OBJECT_DETECTION",
              "stop " + std::to_string(stop + 1) + " view " + std::to_string(view + 1), report);

    log.enter();
    ViewRecord record{goal, move.reached, typesOf(missing, ids), {}, 0.0};
    const DetectionResult detected = robot.detect(record.searched_types);
    record.detections = detected.detections;
    record.sim_time_s = log.simNow();
    std::vector<std::string> new_names;
    for (const Detection& d : detected.detections) {
      if (missing.erase(d.object) == 0) continue;  // not searched, or found before
      report.found.push_back(d);
      new_names.push_back(ids.typeName(ids.typeOf(d.object)));
    }
    report.views.push_back(std::move(record));
    if (++view == s.views.size()) ++stop, view = 0;
    log.leave("OBJECT_DETECTION", new_names.empty() ? "no_objects_found" : "found_objects", next(),
              join(new_names), report);
  }

  log.enter();
  report.scenes = bestScenes(models, ids, recognizer, report.found);
  report.outcome = *end;
  log.leave("SCENE_RECOGNITION", "recognized_scenes", outcomeName(*end),
            std::to_string(report.found.size()) + " objects found", report);
  report.sim_time_s = log.simNow();
  report.wall_time_s = log.wallNow();
  report.observer_wall_s = log.observerWall();
  return report;
}

}  // namespace asr
