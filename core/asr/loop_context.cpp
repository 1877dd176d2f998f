#include "core/asr/loop_context.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace asr {

LoopContext::LoopContext(const AsrModel& model_, const KnownWorld& world, std::uint64_t seed)
    : model(model_),
      rng(seed),
      belief(model_.scene_evidence, static_cast<int>(model_.surface_targets.samples_W.size()),
             model_.presence) {
  if (model.params.direct_search) {
    direct.emplace(world, model.surface_targets, UninformedSearchParams{},
                   model.params.direct_search_radius);
    // Before any prediction, the places the demonstrations showed the objects at are the
    // promising ones: a start that sees nothing looks there first.
    for (const DemonstratedPositions& scene : model.demonstrated)
      for (const auto& [object, positions] : scene) direct->addPredictions(object, positions);
  }
  for (const auto& tree : model.models.scenes) {
    SceneSnapshot s;
    s.name = tree.scene_name;
    scenes.push_back(s);
  }
  for (std::size_t i = 0; i < scenes.size(); ++i)
    scenes[i].missing = static_cast<int>(model.predictors[i].leafObjects().size());
}

void LoopContext::start() {
  inflated_map =
      std::make_shared<const OccupancyGrid>(ep().map().inflated(model.params.nbv.robot_radius));
}

std::vector<Detection> LoopContext::addFound(const std::vector<Detection>& detections) {
  std::vector<Detection> added;
  for (const auto& d : detections) {
    const auto same = [&](const Detection& f) { return f.object == d.object; };
    const auto known = std::find_if(found.begin(), found.end(), same);
    if (known != found.end()) {
      ObjectEstimate& e = estimates[static_cast<std::size_t>(known - found.begin())];
      if (mergeDetection(e, d)) *known = e.estimate;
      continue;
    }
    if (std::any_of(added.begin(), added.end(), same)) continue;
    added.push_back(d);
  }
  for (const Detection& d : added) {
    found.push_back(d);
    estimates.push_back({d, 1});
  }
  return added;
}

void LoopContext::recordView(const std::vector<TypeId>& types) {
  const CameraPoses cameras = ep().cameras();
  memory.add(cameras.X_WP, types);
  const std::vector<int> seen = targetsSeenBy(model.surface_targets, cameras, model.camera_frustum);
  if (direct) direct->markSeen(seen);
  std::vector<int> samples;
  for (const int t : seen)
    if (samples.empty() || samples.back() != t / 4) samples.push_back(t / 4);
  belief.look(samples, types);
  updateVerdicts();
}

bool LoopContext::sought(int scene) const {
  return std::binary_search(model.question.begin(), model.question.end(), scene) &&
         !belief.decided(scene, model.params.absence_probability);
}

bool LoopContext::questionAnswered() const {
  return std::none_of(model.question.begin(), model.question.end(),
                      [&](int s) { return sought(s); });
}

std::vector<ObjectId> LoopContext::soughtObjects() const {
  std::set<ObjectId> out;
  for (const int s : model.question)
    if (sought(s))
      for (const ObjectId o : belief.missing(s)) out.insert(o);
  return {out.begin(), out.end()};
}

std::vector<double> LoopContext::absenceBonus() const {
  const int samples = static_cast<int>(model.surface_targets.samples_W.size());
  std::vector<double> bonus(static_cast<std::size_t>(samples), 0.0);
  for (const int s : model.question)
    if (sought(s))
      for (int k = 0; k < samples; ++k)
        bonus[static_cast<std::size_t>(k)] += samples * belief.unexplained(s, k);
  return bonus;
}

Outcome LoopContext::finishDetection(State state, const std::vector<TypeId>& types,
                                     const DetectionResult& r, const FilteredDetections& in_view,
                                     const std::vector<Detection>& added) {
  if (pending_step) {
    StepRecord& step = *pending_step;
    step.step = ++steps;
    step.state = stateName(state);
    step.sim_time_s = log.simNow();
    step.wall_time_s = log.wallNow();
    step.reached = ep().configuration();
    step.cameras_reached = ep().cameras();
    step.view = ep().views();
    step.path_W = ep().path();
    step.detected = r.detections;
    step.found = found;
  }
  detail = "searched " + names(types) +
           (added.empty() ? ": nothing new" : ": found " + names(added)) +
           rejectionNote(in_view, model.catalogue);
  if (!added.empty()) return Outcome::FoundObjects;  // the step is sent after recognition
  flushStep();
  return Outcome::NoObjectsFound;
}

std::vector<OrientedBox> LoopContext::occluders() const {
  std::vector<OrientedBox> boxes;
  if (!model.params.occlusion_by_found_objects) return boxes;
  for (const Detection& d : found) {
    const Eigen::AlignedBox3d box_O = model.catalogue.type(model.catalogue.typeOf(d.object)).boxO();
    OrientedBox b;
    b.X_WB = d.X_WO * Eigen::Translation3d(box_O.center());
    b.size = box_O.sizes();
    boxes.push_back(b);
  }
  return boxes;
}

void LoopContext::updateVerdicts() {
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const int s = static_cast<int>(i);
    SceneSnapshot& snapshot = scenes[i];
    snapshot.presence = belief.presence(s);
    snapshot.asked = std::binary_search(model.question.begin(), model.question.end(), s);
    snapshot.verdict = belief.recognised(s) ? SceneVerdict::Present
                       : snapshot.presence <= model.params.absence_probability
                           ? SceneVerdict::Absent
                           : SceneVerdict::Undecided;
  }
}

std::string LoopContext::answerNote() const {
  std::ostringstream note;
  note << "answered:";
  for (const int s : model.question)
    note << " " << scenes[s].name << " " << toString(scenes[s].verdict) << " ("
         << scenes[s].presence << ")";
  return note.str();
}

std::string LoopContext::names(const std::vector<Detection>& detections) const {
  std::string s;
  for (const auto& d : detections)
    s += (s.empty() ? "" : ", ") + model.catalogue.objectName(d.object);
  return s;
}

std::string LoopContext::names(const std::vector<TypeId>& types) const {
  std::string s;
  for (const TypeId t : types) s += (s.empty() ? "" : ", ") + model.catalogue.typeName(t);
  return s;
}

void LoopContext::flushStep() {
  if (!pending_step) return;
  pending_step->scenes = scenes;
  if (model.callbacks.on_step)
    log.clock().offClock([&] { model.callbacks.on_step(*pending_step); });
  pending_step.reset();
}

}  // namespace asr
