#pragma once
// The episode's values as Python sees them (docs/python.md, "Episodes"): objects by their names
// (type and instance id) rather than the run's catalogue ids, outcomes and verdicts by the names
// run.json uses, and the conversions both ways, each checking what Python handed in.

#include <optional>
#include <string>
#include <vector>

#include "core/episode/answer.h"
#include "core/episode/episode.h"
#include "core/episode/identity_catalogue.h"
#include "core/episode/look.h"
#include "python/bindings/bindings.h"

namespace asr::python {

struct PyDetection {
  std::string type;
  std::string id;
  Pose3 X_WO = Pose3::Identity();
};

struct PyAnswer {
  std::string reason = "predictions_exhausted";  // an outcome name (docs/asr-loop.md)
  std::vector<PyDetection> found;
  std::vector<SceneAnswer> scenes;
};

// What a Python strategy's next() returns.
struct PyLook {
  std::optional<RobotConfiguration> goal;
  std::optional<std::vector<std::string>> types;  // nothing: every type of the episode
};
struct PyStop {
  PyAnswer answer;
};

// One look as Python reads it.
struct PyLookResult {
  std::optional<RobotConfiguration> goal;
  std::vector<std::string> types;
  RobotConfiguration before, reached;
  std::string move_status;  // "reached", "unreachable" or "aborted"
  std::string move_message;
  double distance = 0, move_duration = 0;  // m, s
  bool detected = false;
  std::vector<PyDetection> detections;
  double detection_duration = 0;                         // s
  double time_after_move = 0, time_after_detection = 0;  // s since the episode's start
  CameraPoses cameras;
};

RunOutcome outcomeNamed(const std::string& name);  // ValueError listing the names otherwise
std::vector<TypeId> typesNamed(const std::vector<std::string>& names,
                               const IdentityCatalogue& catalogue);
RobotConfiguration checked(const RobotConfiguration& c);  // ValueError for a NaN or inf field

PyDetection toPython(const Detection& d, const IdentityCatalogue& catalogue);
Detection fromPython(const PyDetection& d, const IdentityCatalogue& catalogue);
PyAnswer toPython(const Answer& a, const IdentityCatalogue& catalogue);
Answer fromPython(const PyAnswer& a, const IdentityCatalogue& catalogue);
PyLookResult toPython(const LookResult& l, const IdentityCatalogue& catalogue);
Look fromPython(const PyLook& l, const IdentityCatalogue& catalogue);

// The read-only side every episode shows, owned or seen by a strategy: binds its properties on
// `cls` with `get` giving the Episode of a Python object of the class.
template <class Class, class Get>
void bindEpisodeReads(Class& cls, Get get);

// A view of a running episode handed to a Python strategy's next(): valid during that call
// only (after it, every read raises RuntimeError instead of reading freed memory).
struct EpisodeView {
  const Episode* episode = nullptr;
  const Episode& get() const;
};

}  // namespace asr::python

#include "python/bindings/episode_reads.h"
