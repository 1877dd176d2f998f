// asr_sim.Episode and the values it hands over (docs/python.md, "Episodes").
#include <pybind11/stl.h>

#include <chrono>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/scenario/detection_profile.h"
#include "python/bindings/json.h"
#include "python/bindings/strategy_adapter.h"
#include "sim/io/reports/run_report_json.h"
#include "sim/robot/run_world.h"
#include "sim/run/run_folder.h"
#include "sim/search_run.h"

namespace asr::python {
namespace {

py::tuple poseTuple(const Pose3& X) { return py::make_tuple(positionArray(X), quaternionArray(X)); }

// A Python-owned episode: a copy of the scenario as the run uses it, one constellation, a fresh
// simulated robot at its start and the episode (sim::SearchEpisode, as `asr run` builds it).
struct EpisodeHandle {
  ScenarioPtr source;  // keeps the meshes and the learnt models
  Scenario scenario;
  Constellation constellation;
  std::shared_ptr<const ism::SceneModelSet> models;
  std::unique_ptr<sim::SearchEpisode> run;
  std::string strategy = "python";   // what run.json calls the driver
  bool oracle = false;               // the driver saw the ground truth
  std::optional<RunReport> report;   // once it ended through run()
  std::optional<std::string> error;  // the exception that ended it
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::shared_ptr<ContextState> context;

  Episode& episode() {
    if (error) throw std::runtime_error("the episode was ended by an exception: " + *error);
    return run->episode();
  }
  const Episode& read() const { return run->episode(); }
};
using EpisodePtr = std::shared_ptr<EpisodeHandle>;

EpisodePtr makeEpisode(const ScenarioPtr& source, std::optional<int> constellation,
                       std::optional<std::uint64_t> seed, const std::string& budget_of,
                       std::optional<std::vector<std::string>> find,
                       std::optional<std::string> detection) {
  auto h = std::make_shared<EpisodeHandle>();
  h->source = source;
  h->scenario = source->scenario;
  if (seed) h->scenario.parameters.seed = *seed;
  if (detection) {
    try {
      h->scenario.simulation.detection = detectionSettings(parseDetectionProfile(*detection));
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string("detection: ") + e.what());
    }
  }
  if (find) sim::setQuestion(h->scenario, *find);
  h->constellation = sim::chosenConstellation(h->scenario, constellation);
  findStrategy(budget_of);  // ValueError naming every strategy before anything is built
  runReleased([&] {
    h->models = source->models();
    h->run = std::make_unique<sim::SearchEpisode>(
        h->scenario, h->constellation, *h->models, budget_of, h->scenario.parameters.seed,
        sim::buildRunWorld(h->scenario, h->constellation, *source->meshes), *source->meshes);
  });
  return h;
}

std::optional<PyLookResult> look(EpisodeHandle& h, std::optional<RobotConfiguration> goal,
                                 std::optional<std::vector<std::string>> types) {
  Episode& e = h.episode();
  if (e.ended())
    throw std::runtime_error("the episode has ended (" + std::string(outcomeName(*e.outcome())) +
                             ")");
  const Look l = fromPython(PyLook{goal, std::move(types)}, e.catalogue());
  const LookResult* result = nullptr;
  {
    py::gil_scoped_release release;
    result = e.look(l);
  }
  if (result == nullptr) return std::nullopt;
  return toPython(*result, e.catalogue());
}

void stop(EpisodeHandle& h, const PyAnswer& answer) {
  Episode& e = h.episode();
  const Answer a = fromPython(answer, e.catalogue());
  try {
    if (e.ended() && !e.answer())
      e.setAnswer(a);  // the budget ended it: the answer is recorded, the outcome stays
    else
      e.stop(a);
  } catch (const std::logic_error& err) {
    throw py::value_error(err.what());
  }
}

py::object record(EpisodeHandle& h) {
  const Episode& e = h.read();
  if (!e.ended() || !e.answer())
    throw std::runtime_error("the episode has not ended with an answer yet (stop(answer))");
  if (!h.report) {
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - h.started).count();
    h.report = h.run->report({}, wall_s);
  }
  sim::RunInfo info{h.scenario.name,
                    h.constellation.number,
                    h.strategy,
                    false,
                    h.scenario.parameters.seed,
                    {},
                    h.scenario.simulation.detection};
  info.oracle = h.oracle;
  return jsonToPython(nlohmann::ordered_json::parse(sim::runReportJson(*h.report, info)));
}

py::object runOn(EpisodeHandle& h, const py::object& strategy) {
  Episode& e = h.episode();
  if (e.ended() || !e.looks().empty())
    throw std::runtime_error("run() needs an episode that has not looked yet");
  std::unique_ptr<Strategy> s;
  if (py::isinstance<py::str>(strategy)) {
    h.strategy = strategy.cast<std::string>();
    h.oracle = findStrategy(h.strategy).oracle;
    s = h.run->makeStrategy(h.strategy);
  } else {
    h.strategy = py::hasattr(strategy, "name") ? py::str(strategy.attr("name")).cast<std::string>()
                                               : std::string("python");
    s = pythonStrategy(strategy, h.run->inputs());
  }
  try {
    runReleased([&] { h.report = h.run->drive(*s, checkInterrupt); });
  } catch (py::error_already_set& err) {
    h.error = err.what();
    throw;
  } catch (const std::exception& err) {
    h.error = err.what();
    throw;
  }
  {
    py::gil_scoped_release release;  // a Python strategy is let go of with the GIL it takes
    s.reset();
  }
  return record(h);
}

// Benchmark support (tests/bench/python_bench.py): `n` looks of `goal` and `types` made from C++,
// timed in C++, to set beside the same looks made from Python one call at a time.
double timeLooks(EpisodeHandle& h, int n, std::optional<RobotConfiguration> goal,
                 std::optional<std::vector<std::string>> types) {
  Episode& e = h.episode();
  const Look l = fromPython(PyLook{goal, std::move(types)}, e.catalogue());
  py::gil_scoped_release release;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i)
    if (e.look(l) == nullptr) throw std::runtime_error("the budget ended the timed looks");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void bindEpisodeValues(py::module_& m) {
  py::class_<RobotConfiguration>(m, "Configuration",
                                 "A robot configuration: base x, y (m), heading (rad), pan and "
                                 "tilt of the pan-tilt unit (rad), world frame")
      .def(py::init([](double x, double y, double heading, double pan, double tilt) {
             return checked({x, y, heading, pan, tilt});
           }),
           py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("heading") = 0.0, py::arg("pan") = 0.0,
           py::arg("tilt") = 0.0)
      .def_readwrite("x", &RobotConfiguration::x)
      .def_readwrite("y", &RobotConfiguration::y)
      .def_readwrite("heading", &RobotConfiguration::heading)
      .def_readwrite("pan", &RobotConfiguration::pan)
      .def_readwrite("tilt", &RobotConfiguration::tilt)
      .def("__repr__", [](const RobotConfiguration& c) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "Configuration(x=%.4g, y=%.4g, heading=%.4g, pan=%.4g, tilt=%.4g)", c.x, c.y,
                      c.heading, c.pan, c.tilt);
        return std::string(text);
      });

  py::class_<PyDetection>(m, "Detection", "An object (type, id) at a pose in the world frame")
      .def(py::init(
               [](std::string type, std::string id, py::handle position, py::handle quaternion) {
                 return PyDetection{std::move(type), std::move(id),
                                    poseFrom(position, quaternion, "detection")};
               }),
           py::arg("type"), py::arg("id"), py::arg("position"), py::arg("quaternion"))
      .def_readonly("type", &PyDetection::type)
      .def_readonly("id", &PyDetection::id)
      .def_property_readonly("position", [](const PyDetection& d) { return positionArray(d.X_WO); })
      .def_property_readonly("quaternion",
                             [](const PyDetection& d) { return quaternionArray(d.X_WO); })
      .def("__repr__", [](const PyDetection& d) {
        const Eigen::Vector3d p = d.X_WO.translation();
        char text[96];
        std::snprintf(text, sizeof text, " at (%.3f, %.3f, %.3f)>", p.x(), p.y(), p.z());
        return "<Detection " + d.type + "/" + d.id + text;
      });

  py::class_<SceneAnswer>(m, "SceneAnswer", "What a strategy concludes about one scene")
      .def(py::init([](std::string name, double confidence, bool complete,
                       std::optional<double> presence, bool asked,
                       std::optional<std::string> verdict) {
             SceneAnswer s{std::move(name), confidence, complete, presence, asked, std::nullopt};
             if (verdict) {
               if (*verdict == "present")
                 s.verdict = SceneVerdict::Present;
               else if (*verdict == "absent")
                 s.verdict = SceneVerdict::Absent;
               else if (*verdict == "undecided")
                 s.verdict = SceneVerdict::Undecided;
               else
                 throw py::value_error("verdict must be present, absent or undecided, got '" +
                                       *verdict + "'");
             }
             return s;
           }),
           py::arg("name"), py::arg("confidence") = 0.0, py::arg("complete") = false,
           py::arg("presence") = py::none(), py::arg("asked") = true,
           py::arg("verdict") = py::none())
      .def_readonly("name", &SceneAnswer::name)
      .def_readonly("confidence", &SceneAnswer::confidence)
      .def_readonly("complete", &SceneAnswer::complete)
      .def_readonly("presence", &SceneAnswer::presence)
      .def_readonly("asked", &SceneAnswer::asked)
      .def_property_readonly("verdict",
                             [](const SceneAnswer& s) -> std::optional<std::string> {
                               if (!s.verdict) return std::nullopt;
                               return std::string(toString(*s.verdict));
                             })
      .def("__repr__", [](const SceneAnswer& s) {
        return "<SceneAnswer " + s.name + (s.complete ? " complete" : " incomplete") + ">";
      });

  py::class_<PyAnswer>(m, "Answer",
                       "A strategy's answer: why it stopped (an outcome name of run.json), the "
                       "objects it found and one SceneAnswer per scene")
      .def(py::init([](std::string reason, std::vector<PyDetection> found,
                       std::vector<SceneAnswer> scenes) {
             outcomeNamed(reason);
             return PyAnswer{std::move(reason), std::move(found), std::move(scenes)};
           }),
           py::arg("reason"), py::arg("found") = std::vector<PyDetection>{},
           py::arg("scenes") = std::vector<SceneAnswer>{})
      .def_readonly("reason", &PyAnswer::reason)
      .def_readonly("found", &PyAnswer::found)
      .def_readonly("scenes", &PyAnswer::scenes);

  py::class_<PyLookResult>(m, "LookResult", "One look: the move and what the detectors saw")
      .def_readonly("goal", &PyLookResult::goal)
      .def_readonly("types", &PyLookResult::types)
      .def_readonly("before", &PyLookResult::before)
      .def_readonly("reached", &PyLookResult::reached)
      .def_readonly("move_status", &PyLookResult::move_status)
      .def_readonly("move_message", &PyLookResult::move_message)
      .def_readonly("distance", &PyLookResult::distance)
      .def_readonly("move_duration", &PyLookResult::move_duration)
      .def_readonly("detected", &PyLookResult::detected)
      .def_readonly("detections", &PyLookResult::detections)
      .def_readonly("detection_duration", &PyLookResult::detection_duration)
      .def_readonly("time_after_move", &PyLookResult::time_after_move)
      .def_readonly("time_after_detection", &PyLookResult::time_after_detection)
      .def_property_readonly(
          "cameras",
          [](const PyLookResult& l) {
            py::dict d;
            d["pivot"] = poseTuple(l.cameras.X_WP);
            d["left"] = poseTuple(l.cameras.X_WL);
            d["right"] = poseTuple(l.cameras.X_WRc);
            return d;
          },
          "Camera poses after the look: pivot, left, right as (position, quaternion w x y z)");

  py::class_<EpisodeView> view(m, "EpisodeView",
                               "A running episode as a strategy's next() sees it (read-only, "
                               "valid during that call)");
  bindEpisodeReads(view, [](const EpisodeView& v) -> const Episode& { return v.get(); });
}

void bindEpisodes(py::module_& m) {
  py::class_<EpisodeHandle, EpisodePtr> episode(
      m, "Episode",
      "One search episode in a scenario's constellation with a fresh simulated robot: step it "
      "with look() and stop(), or run() a strategy on it");
  episode.def(py::init(&makeEpisode), py::arg("scenario"), py::arg("constellation") = py::none(),
              py::arg("seed") = py::none(), py::arg("budget_of") = "asr",
              py::arg("find") = py::none(), py::arg("detection") = py::none());
  bindEpisodeReads(episode, [](const EpisodeHandle& h) -> const Episode& { return h.read(); });
  episode
      .def("look", &look, py::arg("goal") = py::none(), py::arg("types") = py::none(),
           "Moves to `goal` (None: stays) and detects `types` (None: every type); returns the "
           "LookResult, or None when the budget is spent (the episode then ends: give its answer "
           "with stop())")
      .def("stop", &stop, py::arg("answer"), "Ends the episode with `answer`")
      .def("run", &runOn, py::arg("strategy"),
           "Runs a strategy on the episode from its start: a registered name ('asr', ...), a "
           "Strategy class (made with this episode's context) or object; returns run.json's dict")
      .def("_time_looks", &timeLooks, py::arg("n"), py::arg("goal") = py::none(),
           py::arg("types") = py::none())
      .def("record", &record, "run.json's dict of the ended episode (score included)")
      .def_property_readonly(
          "score", [](EpisodeHandle& h) { return py::dict(record(h)["score"]); },
          "The answer scored against the ground truth (after the end)")
      .def_property_readonly(
          "error", [](const EpisodeHandle& h) { return h.error; },
          "The exception that ended the episode, None otherwise")
      .def_property_readonly(
          "view", [](EpisodeHandle& h) { return EpisodeView{&h.read()}; }, py::keep_alive<0, 1>(),
          "This episode as a strategy's next() sees it")
      .def_property_readonly(
          "context",
          [](EpisodeHandle& h) {
            if (!h.context) h.context = std::make_shared<ContextState>(h.run->inputs());
            return StrategyContext{h.context};
          },
          "The StrategyContext of this episode (to make and call a strategy by hand)");
}

}  // namespace asr::python
