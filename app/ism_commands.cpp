// `asr learn`, `asr recognize`, `asr predict`: scene models on their own (docs/scene-models.md).
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>

#include "app/commands.h"
#include "app/median.h"
#include "core/ism/rotation_invariance.h"
#include "core/ism/scene_demonstration.h"
#include "core/ism/scene_prediction.h"
#include "core/ism/tree_builder.h"
#include "sim/io/ism/ism_json.h"
#include "sim/io/ism/ism_model_file.h"
#include "sim/io/ism/ism_sqlite.h"
#include "sim/io/ism/objects_file.h"
#include "sim/io/scenario/scenario_loader.h"

namespace asr::app {
namespace {

bool isSqlite(const std::string& path) {
  return path.size() > 7 && path.substr(path.size() - 7) == ".sqlite";
}

// A model from our YAML model file or from an original .sqlite with model tables.
ism::SceneModelSet loadModels(const std::string& path, const std::string& scene) {
  if (isSqlite(path)) return sim::loadIsmModels(path, scene);
  ism::SceneModelSet all = sim::readSceneModels(path);
  if (scene.empty()) return all;
  ism::SceneModelSet one{all.type_names, all.instance_ids, {}, {}};
  std::string names;
  for (auto& tree : all.scenes) {
    names += " " + tree.scene_name;
    if (tree.scene_name == scene) one.scenes.push_back(std::move(tree));
  }
  if (one.scenes.empty())
    throw std::invalid_argument(path + ": no scene '" + scene + "' (the file has:" + names + ")");
  return one;
}

// The objects of the file as observations of the model's types; objects of types that no loaded
// scene uses are reported and left out (they cannot vote).
std::vector<ism::Observation> loadObservations(const std::string& path,
                                               ism::SceneModelSet& models) {
  std::vector<ism::Observation> out;
  for (const auto& e : sim::loadObjectsFile(path)) {
    const int type = ism::findName(models.type_names, e.type);
    if (type < 0) {
      std::cerr << path << ":" << e.line << ": type '" << e.type
                << "' is in no loaded scene model; ignored\n";
      continue;
    }
    int instance = e.id.empty() ? -1 : ism::findName(models.instance_ids, e.id);
    if (e.id.empty()) {
      // Without an id, the type's only instance in the models.
      for (const auto& tree : models.scenes)
        for (const auto& ism : tree.isms)
          for (const auto& m : ism.members)
            if (!m.isChildIsm() && m.object.type == type) {
              if (instance >= 0 && instance != m.object.instance)
                throw sim::ScenarioError({sim::Diagnostic{
                    path, e.line, 0, "objects",
                    "type '" + e.type + "' has several instances in the model: give its id"}});
              instance = m.object.instance;
            }
    }
    if (instance < 0) instance = ism::internName(models.instance_ids, e.id);
    out.push_back(ism::Observation{type, instance, e.X_WO, 1.0});
  }
  return out;
}

// The type indices of the names given to --rotation-invariant.
std::vector<int> typesNamed(const std::vector<std::string>& names,
                            const std::vector<std::string>& type_names, const std::string& source) {
  std::vector<int> types;
  for (const std::string& name : names) {
    const int type = ism::findName(type_names, name);
    if (type < 0) {
      std::string known;
      for (const auto& t : type_names) known += " " + t;
      throw std::invalid_argument("--rotation-invariant: no object type '" + name + "' in " +
                                  source + " (its types:" + known + ")");
    }
    types.push_back(type);
  }
  return types;
}

struct RecognitionOptions {
  std::string model, objects, scene, rater = "simple";
  double sensitivity = 0.1, max_angle_deg = 30.0;
  std::vector<std::string> rotation_invariant;  // type names
  bool self_vote_check = false;
  bool json = false;
};

// The objects file's observations, those of rotation-invariant types normalised.
std::vector<ism::Observation> observationsFor(const RecognitionOptions& o,
                                              ism::SceneModelSet& models) {
  const std::vector<int> symmetric = typesNamed(o.rotation_invariant, models.type_names, o.model);
  std::vector<ism::Observation> input = loadObservations(o.objects, models);
  ism::normalizeRotationInvariant(input, symmetric);
  return input;
}

ism::RecognitionParams recognitionParams(const RecognitionOptions& o) {
  ism::RecognitionParams p;
  p.sensitivity = o.sensitivity;
  p.max_angle_deviation = o.max_angle_deg * M_PI / 180.0;
  p.rater = ism::parseRaterType(o.rater);
  p.self_vote_check = o.self_vote_check;
  return p;
}

void addRecognitionOptions(CLI::App* cmd, RecognitionOptions& o) {
  cmd->add_option("model", o.model, "Model: our .yaml model file or an original .sqlite")
      ->required();
  cmd->add_option("objects", o.objects,
                  "Objects file (objects: [{type, id, position, orientation}])")
      ->required();
  cmd->add_option("--scene", o.scene, "Load only this scene's tree");
  cmd->add_option("--sensitivity", o.sensitivity, "Voxel edge length b, metres")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-angle", o.max_angle_deg, "Orientation tolerance, degrees")
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--rater", o.rater, "Confidence formula")
      ->check(CLI::IsMember({"simple", "apo"}));
  cmd->add_option("--rotation-invariant", o.rotation_invariant,
                  "Types symmetric about their Y axis, comma-separated: their spin about Y is "
                  "normalised before recognition (story_1: Cup,PlateDeep)")
      ->delimiter(',');
  cmd->add_flag("--self-vote-check", o.self_vote_check,
                "Reject origins near a reference self-vote that are not one "
                "(the original's selfVoteCheck; off as in the golden runs)");
  cmd->add_flag("--json", o.json, "Print JSON");
}

// Runs `body`, mapping bad input (files, arguments) to exit code 2 and other failures to 1.
int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const sim::ScenarioError& e) {  // input files (ModelFileError among them)
    for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
    return kInvalidInput;
  } catch (const sim::RecordingError& e) {
    std::cerr << e.what() << "\n";
    return kInvalidInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "asr: " << e.what() << "\n";
    return kRuntimeFailure;
  }
}

std::string objectName(const ism::SceneModelSet& m, int type, int instance) {
  return m.type_names.at(type) + "/" + m.instance_ids.at(instance);
}

int recognize(const RecognitionOptions& o, int repeat) {
  ism::SceneModelSet models = loadModels(o.model, o.scene);
  const auto input = observationsFor(o, models);
  const ism::Recognizer recognizer(models, recognitionParams(o));
  std::vector<ism::SceneInstance> result;
  std::vector<double> ms;
  for (int i = 0; i < std::max(repeat, 1); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    result = recognizer.recognize(input);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::optional<sim::CallTiming> timing;
  if (repeat > 0) timing = sim::CallTiming{median(ms), int(ms.size())};
  if (o.json) {
    std::cout << sim::recognitionJson(models, result, timing);
    return kOk;
  }
  for (const auto& s : result) {
    const Eigen::Vector3d p = s.X_WF.translation();
    std::cout << models.scenes[s.scene].scene_name << "  confidence " << std::fixed
              << std::setprecision(4) << s.confidence << "  reference at (" << std::setprecision(3)
              << p.x() << ", " << p.y() << ", " << p.z() << ")\n  matched:";
    for (const auto& m : s.matched) std::cout << " " << objectName(models, m.type, m.instance);
    std::cout << "\n  missing:";
    for (const auto& k : s.missing) std::cout << " " << objectName(models, k.type, k.instance);
    std::cout << "\n";
  }
  if (timing)
    std::cout << "median " << timing->median_ms << " ms over " << timing->calls << " calls\n";
  return kOk;
}

int predict(const RecognitionOptions& o, const std::string& predictor, int poses,
            unsigned long long seed) {
  ism::SceneModelSet models = loadModels(o.model, o.scene);
  const auto input = observationsFor(o, models);
  const ism::Recognizer recognizer(models, recognitionParams(o));
  const auto instances = recognizer.recognize(input);
  std::mt19937_64 rng(seed);
  const std::vector<ism::ScenePrediction> out = ism::predictScenes(
      models, instances,
      predictor == "exhaustive" ? ism::PredictorKind::Exhaustive : ism::PredictorKind::ShortestPath,
      poses, rng);
  if (o.json) {
    std::cout << sim::predictionJson(models, out);
    return kOk;
  }
  for (const auto& sp : out) {
    std::cout << models.scenes[sp.instance.scene].scene_name << "  confidence " << std::fixed
              << std::setprecision(4) << sp.instance.confidence << "  " << sp.poses.size()
              << " predicted poses\n";
    for (const auto& pose : sp.poses) {
      const Eigen::Vector3d p = pose.X_WO.translation();
      std::cout << "  " << objectName(models, pose.type, pose.instance) << " ("
                << std::setprecision(3) << p.x() << ", " << p.y() << ", " << p.z() << ")\n";
    }
  }
  return kOk;
}

struct LearnOptions {
  std::string input, scene, out;
  std::vector<std::string> rotation_invariant;  // type names
  bool flat = false;
};

int learn(const LearnOptions& o) {
  ism::SceneModelSet models;
  std::vector<ism::Demonstration> demos;
  if (isSqlite(o.input)) {
    demos = sim::loadRecordings(o.input, models.type_names, models.instance_ids);
  } else {
    const Scenario s = sim::loadScenario(o.input);
    for (const auto& d : s.scenes) {
      if (!d.recording_path.empty()) {
        auto recorded =
            sim::loadRecordings(d.recording_path, models.type_names, models.instance_ids);
        for (auto& r : recorded)
          if (r.scene_name == d.recording_pattern) demos.push_back(std::move(r));
        continue;
      }
      demos.push_back(ism::demonstrationFromScenario(d, models));
    }
  }
  const std::vector<int> symmetric = typesNamed(o.rotation_invariant, models.type_names, o.input);
  for (auto& d : demos) ism::normalizeRotationInvariant(d, symmetric);
  ism::LearningParams params;
  params.mode = o.flat ? ism::LearningParams::Flat : ism::LearningParams::Tree;
  std::string names;
  for (const auto& d : demos) {
    names += " " + d.scene_name;
    if (!o.scene.empty() && d.scene_name != o.scene) continue;
    ism::addSceneModel(models, ism::learnSceneModel(d, params));
  }
  if (models.scenes.empty())
    throw std::invalid_argument(o.input + ": no scene '" + o.scene + "' to learn (it has:" + names +
                                ")");
  sim::writeSceneModels(models, o.out);
  for (const auto& tree : models.scenes)
    std::cerr << "asr learn: " << tree.scene_name << ": " << tree.isms.size() << " ISMs, height "
              << tree.max_height << "\n";
  std::cout << o.out << "\n";
  return kOk;
}

}  // namespace

void addIsmCommands(CLI::App& cli, int& exit_code) {
  auto* learn_cmd = cli.add_subcommand("learn", "Learn ISM trees from demonstrations");
  auto l = std::make_shared<LearnOptions>();
  learn_cmd->add_option("input", l->input, "A scenario file or an original .sqlite recording")
      ->required();
  learn_cmd->add_option("--scene", l->scene, "Learn only this scene");
  learn_cmd->add_flag("--flat", l->flat, "One single ISM per scene instead of a tree");
  learn_cmd
      ->add_option("--rotation-invariant", l->rotation_invariant,
                   "Types symmetric about their Y axis, comma-separated: their recorded "
                   "spin about Y is normalised before learning")
      ->delimiter(',');
  learn_cmd->add_option("-o,--out", l->out, "Model file to write (.yaml)")->required();
  learn_cmd->callback([l, &exit_code] { exit_code = guarded([&] { return learn(*l); }); });

  auto* rec_cmd = cli.add_subcommand("recognize", "Recognise scenes in a set of objects");
  auto r = std::make_shared<RecognitionOptions>();
  auto repeat = std::make_shared<int>(0);
  addRecognitionOptions(rec_cmd, *r);
  // Bounds: docs/scenario-format.md, "Resource bounds" (command-line options).
  rec_cmd
      ->add_option("--repeat", *repeat,
                   "Recognise N times and report the median time (N in [1, 10000])")
      ->check(CLI::Range(1, 10000));
  rec_cmd->callback(
      [r, repeat, &exit_code] { exit_code = guarded([&] { return recognize(*r, *repeat); }); });

  auto* pred_cmd = cli.add_subcommand("predict", "Predict poses of the missing objects");
  auto p = std::make_shared<RecognitionOptions>();
  auto predictor = std::make_shared<std::string>("shortest");
  auto poses = std::make_shared<int>(100);
  auto seed = std::make_shared<unsigned long long>(1);
  addRecognitionOptions(pred_cmd, *p);
  pred_cmd->add_option("--predictor", *predictor, "shortest (the original's default) or exhaustive")
      ->check(CLI::IsMember({"shortest", "exhaustive"}));
  pred_cmd
      ->add_option("--poses", *poses,
                   "Poses per missing object (exhaustive: at most), in [1, 100000]")
      ->check(CLI::Range(1, 100000));
  pred_cmd->add_option("--seed", *seed, "Seed of the vote draws");
  pred_cmd->callback([p, predictor, poses, seed, &exit_code] {
    exit_code = guarded([&] { return predict(*p, *predictor, *poses, *seed); });
  });
}

}  // namespace asr::app
