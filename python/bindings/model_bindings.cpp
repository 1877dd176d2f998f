// asr_sim.SceneModels: learning, recognition and pose prediction (docs/python.md, "Scene models";
// docs/scene-models.md).
#include <pybind11/stl.h>

#include <memory>
#include <random>

#include "core/ism/recognizer.h"
#include "core/ism/scene_prediction.h"
#include "core/ism/tree_builder.h"
#include "python/bindings/bindings.h"
#include "python/bindings/models.h"
#include "sim/io/ism/ism_sqlite.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/scenario_checks.h"

namespace asr::python {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

ModelsHandle learnFrom(const std::string& path, const std::string& scene, bool flat) {
  auto models = std::make_shared<ism::SceneModelSet>();
  runReleased([&] {
    ism::LearningParams params;
    params.mode = flat ? ism::LearningParams::Flat : ism::LearningParams::Tree;
    if (endsWith(path, ".sqlite")) {
      std::string names;
      for (const auto& d : sim::loadRecordings(path, models->type_names, models->instance_ids)) {
        names += " " + d.scene_name;
        if (scene.empty() || d.scene_name == scene)
          ism::addSceneModel(*models, ism::learnSceneModel(d, params));
      }
      if (models->scenes.empty())
        throw std::invalid_argument(path + ": no scene '" + scene + "' to learn (it has:" + names +
                                    ")");
      return;
    }
    sim::MeshLibrary meshes;
    *models = sim::learnScenarioSceneModels(sim::loadCheckedScenario(path, meshes), params);
    if (!scene.empty()) {
      std::erase_if(models->scenes, [&](const ism::IsmTree& t) { return t.scene_name != scene; });
      if (models->scenes.empty())
        throw std::invalid_argument(path + ": no scene '" + scene + "' to learn");
    }
  });
  return {models};
}

// The object `o` (a mapping with type, id (optional when the models hold one instance of the
// type), position and quaternion) as an observation of `models`.
ism::Observation observationOf(const ism::SceneModelSet& models, const py::handle& o, int index) {
  const std::string what = "objects[" + std::to_string(index) + "]";
  if (!py::isinstance<py::dict>(o))
    throw py::value_error(what + " must be a dict with type, id, position and quaternion");
  const py::dict d = py::reinterpret_borrow<py::dict>(o);
  if (!d.contains("type")) throw py::value_error(what + ": no 'type'");
  const std::string type = py::str(d["type"]);
  const int t = ism::findName(models.type_names, type);
  if (t < 0) throw py::value_error(what + ": type '" + type + "' is in no scene model");
  int instance = -1;
  if (d.contains("id")) {
    instance = ism::findName(models.instance_ids, py::str(d["id"]));
    if (instance < 0)
      throw py::value_error(what + ": " + type + " has no instance '" +
                            std::string(py::str(d["id"])) + "' in the models");
  } else {
    for (const auto& tree : models.scenes)
      for (const auto& ism : tree.isms)
        for (const auto& m : ism.members)
          if (!m.isChildIsm() && m.object.type == t) {
            if (instance >= 0 && instance != m.object.instance)
              throw py::value_error(what + ": type '" + type +
                                    "' has several instances in the models: give its id");
            instance = m.object.instance;
          }
  }
  if (!d.contains("position") || !d.contains("quaternion"))
    throw py::value_error(what + ": needs 'position' and 'quaternion'");
  return {t, instance, poseFrom(d["position"], d["quaternion"], what), 1.0};
}

std::vector<ism::Observation> observationsOf(const ism::SceneModelSet& models,
                                             const py::sequence& objects) {
  std::vector<ism::Observation> out;
  for (std::size_t i = 0; i < objects.size(); ++i)
    out.push_back(observationOf(models, objects[i], static_cast<int>(i)));
  return out;
}

py::dict instanceDict(const ism::SceneModelSet& models, const ism::SceneInstance& s) {
  py::dict d;
  d["scene"] = models.scenes.at(s.scene).scene_name;
  d["confidence"] = s.confidence;
  d["reference_position"] = positionArray(s.X_WF);
  d["reference_quaternion"] = quaternionArray(s.X_WF);
  py::list matched, missing;
  for (const auto& o : s.matched)
    matched.append(
        py::make_tuple(models.type_names.at(o.type), models.instance_ids.at(o.instance)));
  for (const auto& k : s.missing)
    missing.append(
        py::make_tuple(models.type_names.at(k.type), models.instance_ids.at(k.instance)));
  d["matched"] = matched;
  d["missing"] = missing;
  return d;
}

ism::RecognitionParams recognitionParams(double sensitivity, double max_angle,
                                         const std::string& rater) {
  ism::RecognitionParams p;
  p.sensitivity = finite(sensitivity, "sensitivity");
  if (p.sensitivity <= 0) throw py::value_error("sensitivity must be positive (metres)");
  p.max_angle_deviation = finite(max_angle, "max_angle");
  if (max_angle < 0 || max_angle > M_PI) throw py::value_error("max_angle must be in [0, pi] rad");
  try {
    p.rater = ism::parseRaterType(rater);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("rater: ") + e.what());
  }
  return p;
}

py::list recognise(const ModelsHandle& h, const py::sequence& objects, double sensitivity,
                   double max_angle, const std::string& rater) {
  const auto input = observationsOf(*h.models, objects);
  const auto params = recognitionParams(sensitivity, max_angle, rater);
  std::vector<ism::SceneInstance> instances;
  {
    py::gil_scoped_release release;
    instances = ism::Recognizer(*h.models, params).recognize(input);
  }
  py::list out;
  for (const auto& s : instances) out.append(instanceDict(*h.models, s));
  return out;
}

py::list predict(const ModelsHandle& h, const py::sequence& objects, int poses,
                 const std::string& predictor, std::uint64_t seed, double sensitivity,
                 double max_angle, const std::string& rater) {
  if (poses < 1 || poses > 100000) throw py::value_error("poses must be within [1, 100000]");
  if (predictor != "shortest_path" && predictor != "exhaustive")
    throw py::value_error("predictor must be 'shortest_path' or 'exhaustive', got '" + predictor +
                          "'");
  const ism::SceneModelSet& models = *h.models;
  const auto input = observationsOf(models, objects);
  const auto params = recognitionParams(sensitivity, max_angle, rater);
  std::vector<ism::ScenePrediction> out;
  {
    py::gil_scoped_release release;
    const auto instances = ism::Recognizer(models, params).recognize(input);
    std::mt19937_64 rng(seed);
    out = ism::predictScenes(models, instances,
                             predictor == "exhaustive" ? ism::PredictorKind::Exhaustive
                                                       : ism::PredictorKind::ShortestPath,
                             poses, rng);
  }
  py::list result;
  for (const auto& [instance, predicted] : out) {
    py::dict d = instanceDict(models, instance);
    const auto n = static_cast<py::ssize_t>(predicted.size());
    py::array_t<double> positions({n, py::ssize_t{3}}), quaternions({n, py::ssize_t{4}});
    auto p = positions.mutable_unchecked<2>();
    auto q = quaternions.mutable_unchecked<2>();
    py::list types, ids;
    for (py::ssize_t i = 0; i < n; ++i) {
      const Pose3& X = predicted[i].X_WO;
      const Eigen::Quaterniond r(X.rotation());
      for (int k = 0; k < 3; ++k) p(i, k) = X.translation()[k];
      q(i, 0) = r.w(), q(i, 1) = r.x(), q(i, 2) = r.y(), q(i, 3) = r.z();
      types.append(models.type_names.at(predicted[i].type));
      ids.append(models.instance_ids.at(predicted[i].instance));
    }
    d["types"] = types;
    d["ids"] = ids;
    d["positions"] = positions;
    d["quaternions"] = quaternions;
    result.append(d);
  }
  return result;
}

}  // namespace

void bindModels(py::module_& m) {
  py::class_<ModelsHandle>(m, "SceneModels", "ISM trees, one per scene (docs/scene-models.md)")
      .def_property_readonly("scenes",
                             [](const ModelsHandle& h) {
                               std::vector<std::string> names;
                               for (const auto& t : h.models->scenes) names.push_back(t.scene_name);
                               return names;
                             })
      .def_property_readonly("types", [](const ModelsHandle& h) { return h.models->type_names; })
      .def("recognise", &recognise, py::arg("objects"), py::arg("sensitivity") = 0.1,
           py::arg("max_angle") = 30.0 * M_PI / 180.0, py::arg("rater") = "simple",
           "Scene instances of `objects` (dicts: type, id, position (3,), quaternion (w, x, y, z)) "
           "by descending confidence: dicts with scene, confidence, reference_position, "
           "reference_quaternion, matched and missing ((type, id) pairs). Sensitivity in metres, "
           "max_angle in radians")
      .def("predict", &predict, py::arg("objects"), py::arg("poses") = 100,
           py::arg("predictor") = "shortest_path", py::arg("seed") = 1,
           py::arg("sensitivity") = 0.1, py::arg("max_angle") = 30.0 * M_PI / 180.0,
           py::arg("rater") = "simple",
           "For each scene's best instance of `objects`, `poses` predicted poses of its missing "
           "objects (paper Sec. V): the instance's dict with types, ids (one per pose), positions "
           "(N, 3) and quaternions (N, 4, w x y z) as numpy arrays");
  m.def("learn_models", &learnFrom, py::arg("path"), py::arg("scene") = "", py::arg("flat") = false,
        "Scene models learnt from a scenario file or an original .sqlite recording (each of its "
        "demonstrations, or only `scene`); flat: one ISM per scene instead of a tree");
}

}  // namespace asr::python
