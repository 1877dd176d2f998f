#include "core/asr/scene_question.h"

#include <set>
#include <stdexcept>

#include "core/asr/scene_answers.h"
#include "core/asr/scene_place_prior.h"

namespace asr {

std::vector<int> questionScenes(const ism::SceneModelSet& models,
                                const std::vector<std::string>& find) {
  std::set<int> scenes;
  for (const std::string& name : find) {
    int index = -1;
    for (std::size_t s = 0; s < models.scenes.size(); ++s)
      if (models.scenes[s].scene_name == name) index = static_cast<int>(s);
    if (index < 0) {
      std::string known;
      for (const ism::IsmTree& tree : models.scenes)
        known += (known.empty() ? "" : ", ") + tree.scene_name;
      throw std::invalid_argument("no scene '" + name + "' to find (scenes: " + known + ")");
    }
    scenes.insert(index);
  }
  if (find.empty())
    for (std::size_t s = 0; s < models.scenes.size(); ++s) scenes.insert(static_cast<int>(s));
  return {scenes.begin(), scenes.end()};
}

std::map<ObjectId, std::vector<Eigen::Vector3d>> demonstratedPositions(
    const ism::SceneModelSet& models, const IdentityCatalogue& catalogue, int scene) {
  std::map<ObjectId, std::vector<Eigen::Vector3d>> out;
  if (scene >= static_cast<int>(models.demonstrations.size())) return out;
  for (const ism::Track& track : models.demonstrations[scene].tracks) {
    std::vector<Eigen::Vector3d>& positions =
        out[catalogue.objectOfModel(track.type, track.instance)];
    for (const auto& X_WO : track.poses)
      if (X_WO) positions.push_back(X_WO->translation());
  }
  return out;
}

std::vector<DemonstratedPositions> demonstratedPositions(const ism::SceneModelSet& models,
                                                         const IdentityCatalogue& catalogue) {
  std::vector<DemonstratedPositions> out;
  for (std::size_t s = 0; s < models.scenes.size(); ++s)
    out.push_back(demonstratedPositions(models, catalogue, static_cast<int>(s)));
  return out;
}

std::vector<SceneEvidenceModel> sceneEvidenceModels(
    const ism::SceneModelSet& models, const IdentityCatalogue& catalogue,
    const std::vector<DemonstratedPositions>& demonstrated,
    const std::vector<Eigen::Vector3d>& samples_W, double radius, double demonstration_weight) {
  std::vector<SceneEvidenceModel> out;
  for (int s = 0; s < static_cast<int>(models.scenes.size()); ++s) {
    SceneEvidenceModel model;
    for (const ObjectId o : sceneObjects(models, catalogue, s)) {
      model.objects.push_back(o);
      model.types.push_back(catalogue.typeOf(o));
    }
    std::vector<Eigen::Vector3d> shown;
    for (const auto& [object, positions] : demonstrated.at(static_cast<std::size_t>(s)))
      shown.insert(shown.end(), positions.begin(), positions.end());
    model.place_prior = scenePlacePrior(samples_W, shown, radius, demonstration_weight);
    out.push_back(std::move(model));
  }
  return out;
}

}  // namespace asr
