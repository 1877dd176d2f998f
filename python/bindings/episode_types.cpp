#include "python/bindings/episode_types.h"

#include <cmath>

namespace asr::python {
namespace {

constexpr RunOutcome kOutcomes[] = {
    RunOutcome::AllScenesRecognized, RunOutcome::AllObjectsFound, RunOutcome::PredictionsExhausted,
    RunOutcome::ViewLimit,           RunOutcome::TimeLimit,       RunOutcome::NothingDetected,
    RunOutcome::ViewsExhausted,      RunOutcome::SurfacesCovered, RunOutcome::QuestionAnswered};

const char* moveStatusName(MoveStatus s) {
  switch (s) {
    case MoveStatus::Reached:
      return "reached";
    case MoveStatus::Unreachable:
      return "unreachable";
    case MoveStatus::Aborted:
      return "aborted";
  }
  return "?";
}

}  // namespace

RunOutcome outcomeNamed(const std::string& name) {
  std::string names;
  for (const RunOutcome o : kOutcomes) {
    if (name == outcomeName(o)) return o;
    names += std::string(names.empty() ? "" : ", ") + outcomeName(o);
  }
  throw py::value_error("unknown outcome '" + name + "' (expected one of " + names + ")");
}

std::vector<TypeId> typesNamed(const std::vector<std::string>& names,
                               const IdentityCatalogue& catalogue) {
  std::vector<TypeId> out;
  for (const std::string& n : names) {
    const auto t = catalogue.findType(n);
    if (!t) {
      std::string known;
      for (int i = 0; i < catalogue.typeCount(); ++i) known += " " + catalogue.typeName(TypeId{i});
      throw py::value_error("unknown object type '" + n + "' (the episode's types:" + known + ")");
    }
    out.push_back(*t);
  }
  return out;
}

RobotConfiguration checked(const RobotConfiguration& c) {
  finite(c.x, "configuration x");
  finite(c.y, "configuration y");
  finite(c.heading, "configuration heading");
  finite(c.pan, "configuration pan");
  finite(c.tilt, "configuration tilt");
  return c;
}

PyDetection toPython(const Detection& d, const IdentityCatalogue& catalogue) {
  return {catalogue.typeName(catalogue.typeOf(d.object)), catalogue.instanceName(d.object), d.X_WO};
}

Detection fromPython(const PyDetection& d, const IdentityCatalogue& catalogue) {
  const auto id = catalogue.findObject(d.type, d.id);
  if (!id) throw py::value_error("the episode has no object " + d.type + "/" + d.id);
  if (!d.X_WO.matrix().allFinite())
    throw py::value_error("the pose of " + d.type + "/" + d.id + " is not finite");
  return {*id, d.X_WO};
}

PyAnswer toPython(const Answer& a, const IdentityCatalogue& catalogue) {
  PyAnswer out{outcomeName(a.reason), {}, a.scenes};
  for (const Detection& d : a.found) out.found.push_back(toPython(d, catalogue));
  return out;
}

Answer fromPython(const PyAnswer& a, const IdentityCatalogue& catalogue) {
  Answer out;
  out.reason = outcomeNamed(a.reason);
  for (const PyDetection& d : a.found) out.found.push_back(fromPython(d, catalogue));
  for (const SceneAnswer& s : a.scenes) {
    if (!std::isfinite(s.confidence) || s.confidence < 0 || s.confidence > 1)
      throw py::value_error("scene " + s.name + ": confidence must be in [0, 1]");
    if (s.presence && (!std::isfinite(*s.presence) || *s.presence < 0 || *s.presence > 1))
      throw py::value_error("scene " + s.name + ": presence must be in [0, 1]");
  }
  out.scenes = a.scenes;
  return out;
}

PyLookResult toPython(const LookResult& l, const IdentityCatalogue& catalogue) {
  PyLookResult out;
  out.goal = l.look.goal;
  out.types = typeNames(catalogue, l.look.types);
  out.before = l.before;
  out.reached = l.reached;
  out.move_status = moveStatusName(l.move.status);
  out.move_message = l.move.message;
  out.distance = l.move.distance_m;
  out.move_duration = l.move.duration_s;
  out.detected = l.detected;
  for (const Detection& d : l.detection.detections)
    out.detections.push_back(toPython(d, catalogue));
  out.detection_duration = l.detection.duration_s;
  out.time_after_move = l.time_after_move_s;
  out.time_after_detection = l.time_after_detection_s;
  out.cameras = l.cameras;
  return out;
}

Look fromPython(const PyLook& l, const IdentityCatalogue& catalogue) {
  Look out;
  if (l.goal) out.goal = checked(*l.goal);
  if (l.types) {
    out.types = typesNamed(*l.types, catalogue);
  } else {
    for (int i = 0; i < catalogue.typeCount(); ++i) out.types.push_back(TypeId{i});
  }
  return out;
}

const Episode& EpisodeView::get() const {
  if (episode == nullptr)
    throw std::runtime_error(
        "this episode view was handed to a strategy's next() and is no longer valid: read the "
        "episode inside next()");
  return *episode;
}

}  // namespace asr::python
