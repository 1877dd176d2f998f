// asr_sim.load_scenario, Scenario, Constellation and variants (docs/python.md, "Scenarios").
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "core/evaluation/emplacement_family.h"
#include "core/evaluation/run_scores.h"
#include "python/bindings/bindings.h"
#include "python/bindings/models.h"
#include "sim/evaluation/batch_run.h"
#include "sim/evaluation/variant_runs.h"
#include "sim/io/atomic_file.h"
#include "sim/io/scenario/scenario_loader.h"
#include "sim/io/scenario/variant_scenario.h"
#include "sim/robot/static_world.h"
#include "sim/scenario_checks.h"

namespace asr::python {
namespace {

ScenarioPtr loadScenarioFile(const std::string& path) {
  auto h = std::make_shared<ScenarioHandle>();
  runReleased([&] { h->scenario = sim::loadCheckedScenario(path, *h->meshes); });
  return h;
}

py::dict objectDict(const PlacedObject& o) {
  py::dict d;
  d["type"] = o.type;
  d["id"] = o.id;
  d["position"] = positionArray(o.X_WO);
  d["quaternion"] = quaternionArray(o.X_WO);
  return d;
}

py::dict constellationDict(const Constellation& c) {
  py::dict d;
  d["number"] = c.number;
  d["description"] = c.description;
  const RobotStart& r = c.robot_start;
  d["robot_start"] =
      py::dict(py::arg("x") = r.x, py::arg("y") = r.y, py::arg("heading") = r.heading,
               py::arg("pan") = r.pan, py::arg("tilt") = r.tilt);
  py::list objects;
  for (const PlacedObject& o : c.objects) objects.append(objectDict(o));
  d["objects"] = objects;
  d["present_scenes"] = c.present_scenes;
  return d;
}

// Variant `index` of the batch (family, magnitude, seed) of constellation `number`: the same
// draws as `asr evaluate`'s variant with that index.
ScenarioPtr variantOf(const ScenarioPtr& base, const std::string& family, double magnitude,
                      std::optional<std::uint64_t> seed, int index,
                      std::optional<int> constellation) {
  if (index < 0 || index >= sim::kMaxBatchRuns)
    throw py::value_error("index must be within [0, " + std::to_string(sim::kMaxBatchRuns) +
                          "), got " + std::to_string(index));
  sim::BatchOptions options;
  options.family = family;
  options.magnitudes = {magnitude};
  options.runs = index + 1;
  options.seed = seed;
  options.strategies = {evaluation::kOracleStrategy};
  const sim::BatchSpec spec = sim::checkedBatchSpec(options, base->scenario.parameters.seed);
  const Scenario& s = base->scenario;
  const int number = constellation.value_or(s.constellations.front().number);
  const Constellation* c = s.findConstellation(number);
  if (c == nullptr)
    throw py::value_error(s.source_path + ": no constellation " + std::to_string(number));
  const sim::VariantSpec v = sim::batchVariants(spec).at(index);
  auto out = std::make_shared<ScenarioHandle>();
  runReleased([&] {
    const auto models = base->models();
    const sim::StaticWorld statics(s, *base->meshes);
    const sim::BatchContext ctx{s, *c, *models, *base->meshes, statics};
    const sim::PlacedVariant placed = sim::placeVariant(ctx, spec, v);
    if (!placed.world)
      throw std::invalid_argument(sim::variantName(s, spec, v) +
                                  " is unplaceable: " + placed.failure);
    const std::string name = sim::variantName(s, spec, v);
    const std::filesystem::path dir = std::filesystem::path(s.source_path).parent_path();
    const std::string yaml =
        sim::variantScenarioYaml(s, placed.constellation_yaml, name, v.seed, dir);
    out->scenario = sim::loadScenarioFromString(yaml, (dir / (name + ".yaml")).string());
    out->meshes = base->meshes;
    out->base = base;
    out->constellation_yaml = placed.constellation_yaml;
    out->variant_seed = v.seed;
  });
  return out;
}

void writeVariant(const ScenarioPtr& h, const std::filesystem::path& path) {
  if (!h->base)
    throw py::value_error(h->scenario.name +
                          " is a scenario file already (only a variant is written)");
  const std::filesystem::path dir = path.parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  sim::writeFileAtomically(
      path.string(),
      sim::variantScenarioYaml(h->base->scenario, h->constellation_yaml, h->scenario.name,
                               h->variant_seed, dir.empty() ? "." : dir));
}

}  // namespace

void bindScenarios(py::module_& m) {
  py::class_<ScenarioHandle, ScenarioPtr>(m, "Scenario",
                                          "A scenario file, loaded and checked as `asr validate` "
                                          "checks it (docs/scenario-format.md)")
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.scenario.name; })
      .def_property_readonly("path", [](const ScenarioHandle& h) { return h.scenario.source_path; })
      .def_property_readonly("seed",
                             [](const ScenarioHandle& h) { return h.scenario.parameters.seed; })
      .def_property_readonly("scenes",
                             [](const ScenarioHandle& h) {
                               std::vector<std::string> names;
                               for (const auto& d : h.scenario.scenes) names.push_back(d.name);
                               return names;
                             })
      .def_property_readonly("object_types",
                             [](const ScenarioHandle& h) {
                               std::vector<std::string> names;
                               for (const auto& t : h.scenario.object_types)
                                 names.push_back(t.name);
                               return names;
                             })
      .def_property_readonly("constellations",
                             [](const ScenarioHandle& h) {
                               py::list out;
                               for (const auto& c : h.scenario.constellations)
                                 out.append(constellationDict(c));
                               return out;
                             })
      .def_property_readonly("is_variant", [](const ScenarioHandle& h) { return bool(h.base); })
      .def(
          "models",
          [](const ScenarioPtr& h) {
            ModelsHandle models;
            runReleased([&] { models.models = h->models(); });
            return models;
          },
          "The scene models learnt from the scenario's demonstrations (as every run learns them; "
          "learnt once, then cached)")
      .def("variant", &variantOf, py::arg("family"), py::arg("magnitude") = 1.0,
           py::arg("seed") = py::none(), py::arg("index") = 0,
           py::arg("constellation") = py::none(),
           "Variant `index` of constellation `constellation` by `family` at `magnitude`, from the "
           "batch seed `seed` (default the scenario's): the variant `asr evaluate` runs with that "
           "number (docs/evaluation.md). A Scenario holding that one constellation")
      .def("write", &writeVariant, py::arg("path"),
           "Writes a variant as a scenario file that `asr run` replays exactly")
      .def("__repr__", [](const ScenarioHandle& h) {
        return "<asr_sim.Scenario '" + h.scenario.name + "' from " + h.scenario.source_path + ">";
      });

  m.def("load_scenario", &loadScenarioFile, py::arg("path"),
        "Loads and checks a scenario file; ValueError with `asr validate`'s messages "
        "(FILE:LINE:COLUMN: KEY: ...) on bad input");
}

}  // namespace asr::python
