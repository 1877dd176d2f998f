// asr_sim's run and evaluate, the same code as `asr run` and `asr evaluate` (docs/python.md):
// each returns what the CLI writes (run.json's dict, runs.jsonl's records) and, given a folder,
// writes the same files.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "core/nbv/nbv_parameters.h"
#include "core/scenario/detection_profile.h"
#include "python/bindings/bindings.h"
#include "python/bindings/json.h"
#include "sim/evaluation/batch_run.h"
#include "sim/io/reports/evaluation_files.h"
#include "sim/io/reports/run_report_json.h"
#include "sim/render/image_io.h"
#include "sim/run/run_folder.h"
#include "sim/scenario_checks.h"

namespace asr::python {
namespace {

void applyDetection(const std::optional<std::string>& detection, Scenario& s) {
  if (!detection) return;
  try {
    s.simulation.detection = detectionSettings(parseDetectionProfile(*detection));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("detection: ") + e.what());
  }
}

py::dict runScenario(const ScenarioPtr& source, const std::string& strategy,
                     std::optional<int> constellation, std::optional<std::uint64_t> seed,
                     std::optional<std::vector<std::string>> find,
                     std::optional<std::string> detection, std::optional<std::filesystem::path> out,
                     const std::string& snapshots, bool nbv_problems, bool force, bool replay,
                     std::optional<std::string> aggregation, const std::string& formats) {
  Scenario s = source->scenario;
  if (seed) s.parameters.seed = *seed;
  applyDetection(detection, s);
  if (find) sim::setQuestion(s, *find);
  const Constellation& c = sim::chosenConstellation(s, constellation);
  findStrategy(strategy);  // ValueError naming every strategy
  sim::SearchOverrides overrides;
  if (aggregation) {
    try {
      overrides.aggregation = nbv::parseAggregation(*aggregation);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string("aggregation: ") + e.what());
    }
  }
  sim::SnapshotMode mode;
  try {
    mode = sim::parseSnapshotMode(snapshots);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("snapshots: ") + e.what());
  }
  std::vector<sim::FigureFormat> picture_formats;
  try {
    picture_formats = sim::parseFigureFormats(formats);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("formats: ") + e.what());
  }
  std::string json;
  std::vector<std::string> files;
  runReleased([&] {
    const auto models = source->models();
    if (out) {
      sim::RunRequest request{
          s,     c,      *models,   strategy, mode,           *out,           nbv_problems,
          force, replay, overrides, {},       checkInterrupt, picture_formats};
      const sim::RunFolder folder = sim::runIntoFolder(request, *source->meshes);
      for (const auto& o : folder.outputs) files.push_back((*out / o.file).string());
      std::ifstream in(*out / "run.json");
      json.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      return;
    }
    AsrCallbacks callbacks;
    callbacks.before_action = checkInterrupt;
    const RunReport report = sim::runSearch(s, c, *models, strategy, s.parameters.seed,
                                            *source->meshes, callbacks, {}, overrides);
    sim::RunInfo info{s.name,
                      c.number,
                      strategy,
                      findStrategy(strategy).oracle,
                      s.parameters.seed,
                      {},
                      s.simulation.detection};
    json = sim::runReportJson(report, info);
  });
  py::dict result = jsonToPython(nlohmann::ordered_json::parse(json));
  if (out) result["files"] = files;
  return result;
}

py::dict evaluateScenario(const std::string& path, const std::string& family,
                          std::vector<double> magnitudes, int runs,
                          std::optional<std::uint64_t> seed, std::vector<std::string> strategies,
                          std::optional<int> constellation, std::optional<std::string> detection,
                          int jobs, std::optional<std::filesystem::path> out,
                          std::optional<std::filesystem::path> write_scenarios,
                          const std::string& shard, const std::string& formats) {
  sim::MeshLibrary meshes;
  Scenario s;
  runReleased([&] { s = sim::loadCheckedScenario(path, meshes); });
  applyDetection(detection, s);
  const sim::BatchOptions options{family, magnitudes, runs, seed, strategies, shard, jobs};
  sim::BatchRequest request{path,
                            s,
                            constellation,
                            sim::checkedBatchSpec(options, s.parameters.seed),
                            jobs,
                            out.value_or(std::filesystem::path()),
                            write_scenarios.value_or(std::filesystem::path()),
                            {},
                            {},
                            {}};
  if (detection) request.detection_override = s.simulation.detection.profile;
  try {
    request.formats = sim::parseFigureFormats(formats);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("formats: ") + e.what());
  }
  sim::BatchHooks hooks;
  hooks.stop = interruptRequested;
  sim::BatchResult result;
  runReleased([&] { result = sim::runBatch(request, meshes, hooks); });
  py::list records;
  for (const auto& r : result.records)
    records.append(jsonToPython(nlohmann::ordered_json::parse(sim::runRecordLine(r))));
  py::dict d;
  d["dir"] = result.dir.string();
  d["records"] = records;
  d["files"] = result.paths;
  d["stopped"] = result.stopped;
  return d;
}

py::array_t<std::uint8_t> readImage(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    PyErr_SetString(PyExc_FileNotFoundError, (path + ": no such file").c_str());
    throw py::error_already_set();
  }
  sim::Image image;
  try {
    py::gil_scoped_release release;
    image = sim::readPng(path);
  } catch (const std::runtime_error& e) {
    throw py::value_error(e.what());
  }
  py::array_t<std::uint8_t> a({image.height, image.width, 4});
  std::copy(image.rgba.begin(), image.rgba.end(), a.mutable_data());
  return a;
}

}  // namespace

void bindRuns(py::module_& m) {
  m.def("_run", &runScenario, py::arg("scenario"), py::arg("strategy"), py::arg("constellation"),
        py::arg("seed"), py::arg("find"), py::arg("detection"), py::arg("out"),
        py::arg("snapshots"), py::arg("nbv_problems"), py::arg("force"), py::arg("replay"),
        py::arg("aggregation"), py::arg("formats"));
  m.def("_evaluate", &evaluateScenario, py::arg("scenario"), py::arg("family"),
        py::arg("magnitudes"), py::arg("runs"), py::arg("seed"), py::arg("strategies"),
        py::arg("constellation"), py::arg("detection"), py::arg("jobs"), py::arg("out"),
        py::arg("write_scenarios"), py::arg("shard"), py::arg("formats"));
  m.def("read_image", &readImage, py::arg("path"),
        "A PNG file (a step picture, an overview, a plot) as a (height, width, 4) uint8 RGBA "
        "array");
}

}  // namespace asr::python
