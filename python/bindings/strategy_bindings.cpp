// asr_sim.StrategyContext, Look, Stop and register_strategy (docs/python.md).
#include <pybind11/stl.h>

#include <set>

#include "core/asr/scene_answers.h"
#include "core/strategies/aimed_view.h"
#include "python/bindings/strategy_adapter.h"

namespace asr::python {
namespace {

// A Python object kept by a C++ registry entry that may outlive the interpreter: released with
// the GIL while Python runs, left alone after it has finalised.
std::shared_ptr<py::object> keepPython(py::object o) {
  return {new py::object(std::move(o)), [](py::object* p) {
            if (Py_IsInitialized()) {
              py::gil_scoped_acquire gil;
              delete p;
            }
          }};
}

}  // namespace

ContextState::ContextState(const StrategyInputs& in)
    : inputs(in),
      targets(surfaceTargets(in.world.world, in.us)),
      recognizer(in.models, in.params.recognition) {}

ContextState& StrategyContext::get() const {
  if (!state->alive)
    throw std::runtime_error("this strategy context belongs to a run that is over");
  return *state;
}

PyStrategy::PyStrategy(py::object instance, std::shared_ptr<ContextState> context,
                       std::shared_ptr<const IdentityCatalogue> catalogue)
    : instance_(std::move(instance)),
      context_(std::move(context)),
      catalogue_(std::move(catalogue)) {
  py::gil_scoped_acquire gil;
  for (const char* method : {"next", "answer_so_far"})
    if (!py::hasattr(instance_, method))
      throw py::type_error(std::string("a strategy needs a method ") + method +
                           "() (docs/python.md)");
}

PyStrategy::~PyStrategy() {
  py::gil_scoped_acquire gil;
  if (context_) context_->alive = false;
  instance_ = py::object();
}

Action PyStrategy::next(const Episode& episode) {
  py::gil_scoped_acquire gil;
  py::object view = py::cast(EpisodeView{&episode});
  struct Invalidate {
    py::object& view;
    ~Invalidate() { view.cast<EpisodeView&>().episode = nullptr; }
  } invalidate{view};
  const py::object action = instance_.attr("next")(view);
  if (py::isinstance<PyLook>(action))
    return Action::lookAt(fromPython(action.cast<const PyLook&>(), *catalogue_));
  if (py::isinstance<PyStop>(action))
    return Action::stopWith(fromPython(action.cast<const PyStop&>().answer, *catalogue_));
  throw py::type_error("a strategy's next() must return asr_sim.Look or asr_sim.Stop, got " +
                       std::string(py::str(py::type::of(action))));
}

Answer PyStrategy::answerSoFar() const {
  py::gil_scoped_acquire gil;
  const py::object answer = instance_.attr("answer_so_far")();
  if (!py::isinstance<PyAnswer>(answer))
    throw py::type_error("a strategy's answer_so_far() must return asr_sim.Answer, got " +
                         std::string(py::str(py::type::of(answer))));
  return fromPython(answer.cast<const PyAnswer&>(), *catalogue_);
}

std::unique_ptr<Strategy> pythonStrategy(const py::object& strategy, const StrategyInputs& inputs) {
  py::gil_scoped_acquire gil;
  auto context = std::make_shared<ContextState>(inputs);
  py::object instance = strategy;
  if (py::isinstance<py::type>(strategy) || !py::hasattr(strategy, "next"))
    instance = strategy(StrategyContext{context});
  return std::make_unique<PyStrategy>(std::move(instance), std::move(context), inputs.catalogue);
}

void bindStrategies(py::module_& m) {
  py::class_<PyLook>(m, "Look",
                     "A strategy's next action: move to `goal` (None: stay) and detect "
                     "`types` (None: every type) there")
      .def(py::init([](std::optional<RobotConfiguration> goal,
                       std::optional<std::vector<std::string>> types) {
             if (goal) checked(*goal);
             return PyLook{goal, std::move(types)};
           }),
           py::arg("goal") = py::none(), py::arg("types") = py::none())
      .def_readonly("goal", &PyLook::goal)
      .def_readonly("types", &PyLook::types);
  py::class_<PyStop>(m, "Stop", "A strategy's last action: stop with `answer`")
      .def(py::init([](PyAnswer answer) { return PyStop{std::move(answer)}; }), py::arg("answer"))
      .def_readonly("answer", &PyStop::answer);

  py::class_<StrategyContext>(m, "StrategyContext",
                              "What a strategy is made from: the known world (no ground truth), "
                              "the scene models, the run's seed and parameters, and helpers")
      .def_property_readonly("seed", [](const StrategyContext& c) { return c.get().inputs.seed; })
      .def_property_readonly(
          "required_confidence",
          [](const StrategyContext& c) { return c.get().inputs.params.required_scene_confidence; })
      .def_property_readonly("types",
                             [](const StrategyContext& c) {
                               const IdentityCatalogue& cat = *c.get().inputs.catalogue;
                               std::vector<std::string> names;
                               for (int i = 0; i < cat.typeCount(); ++i)
                                 names.push_back(cat.typeName(TypeId{i}));
                               return names;
                             })
      .def_property_readonly("scenes",
                             [](const StrategyContext& c) {
                               std::vector<std::string> names;
                               for (const auto& t : c.get().inputs.models.scenes)
                                 names.push_back(t.scene_name);
                               return names;
                             })
      .def_property_readonly(
          "scene_objects",
          [](const StrategyContext& c) {
            const ContextState& s = c.get();
            std::vector<std::pair<std::string, std::string>> out;
            for (const ObjectId o : sceneObjects(s.inputs.models, *s.inputs.catalogue))
              out.emplace_back(s.inputs.catalogue->typeName(s.inputs.catalogue->typeOf(o)),
                               s.inputs.catalogue->instanceName(o));
            return out;
          },
          "Every object of every scene model, as (type, id)")
      .def_property_readonly(
          "surface_points",
          [](const StrategyContext& c) {
            const auto& samples = c.get().targets.samples_W;
            py::array_t<double> a({static_cast<py::ssize_t>(samples.size()), py::ssize_t{3}});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < samples.size(); ++i)
              for (int k = 0; k < 3; ++k) v(i, k) = samples[i][k];
            return a;
          },
          "Points spread over every support surface, (N, 3) in metres, world frame")
      .def(
          "view_at",
          [](const StrategyContext& c, py::handle point,
             const EpisodeView& episode) -> std::optional<RobotConfiguration> {
            ContextState& s = c.get();
            const Pose3 at = poseFrom(point, py::make_tuple(1.0, 0.0, 0.0, 0.0), "point");
            const Episode& e = episode.get();
            if (!s.free) s.free = e.map().inflated(s.inputs.world.robot.radius);
            return viewAt(at.translation(), e.configuration(), *s.free, s.inputs.world.robot);
          },
          py::arg("point"), py::arg("episode"),
          "A configuration that looks straight at `point` from a free base position about a "
          "metre away, nearest the robot; None when no free position sees it")
      .def(
          "points_seen",
          [](const StrategyContext& c, const PyLookResult& look) {
            const ContextState& s = c.get();
            std::set<int> points;
            if (look.detected)
              for (const int t :
                   targetsSeenBy(s.targets, look.cameras, s.inputs.world.robot.frustum))
                points.insert(t / 4);
            return std::vector<int>(points.begin(), points.end());
          },
          py::arg("look"),
          "Indices of the surface_points the look's cameras saw (none when it did not detect)")
      .def(
          "recognise",
          [](const StrategyContext& c, const std::vector<PyDetection>& found) {
            const ContextState& s = c.get();
            std::vector<Detection> detections;
            for (const PyDetection& d : found)
              detections.push_back(fromPython(d, *s.inputs.catalogue));
            py::gil_scoped_release release;
            return recogniseScenes(s.inputs.models, *s.inputs.catalogue, s.recognizer, detections);
          },
          py::arg("found"),
          "The scenes recognised in `found` (one SceneAnswer per scene model, in model order)");

  m.def(
      "_register_strategy",
      [](const std::string& name, const std::string& description, py::object factory) {
        auto kept = keepPython(std::move(factory));
        registerStrategy({name, description, false,
                          [kept](const StrategyInputs& in, const GroundTruth*) {
                            return pythonStrategy(*kept, in);
                          },
                          &scenarioBudget});
      },
      py::arg("name"), py::arg("description"), py::arg("factory"));
  m.def(
      "strategies",
      [] {
        const std::string names = strategyNames(",");
        std::vector<std::string> out;
        std::size_t from = 0;
        while (from <= names.size()) {
          const std::size_t comma = std::min(names.find(',', from), names.size());
          out.push_back(names.substr(from, comma - from));
          from = comma + 1;
        }
        return out;
      },
      "Every strategy a run can use by name: the built-in ones, then those registered");
}

}  // namespace asr::python
