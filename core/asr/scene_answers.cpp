#include "core/asr/scene_answers.h"

#include <algorithm>
#include <set>

namespace asr {

std::vector<ism::Observation> observationsOf(const std::vector<Detection>& found,
                                             const IdentityCatalogue& catalogue) {
  std::vector<ism::Observation> input;
  for (const Detection& d : found)
    if (const auto key = catalogue.modelKeyOf(d.object))
      input.push_back({key->type, key->instance, d.X_WO, 1.0});
  return input;
}

std::vector<SceneAnswer> recogniseScenes(const ism::SceneModelSet& models,
                                         const IdentityCatalogue& catalogue,
                                         const ism::Recognizer& recognizer,
                                         const std::vector<Detection>& found) {
  const std::vector<ism::SceneInstance> instances =
      recognizer.recognize(observationsOf(found, catalogue));
  std::vector<SceneAnswer> out;
  for (std::size_t s = 0; s < models.scenes.size(); ++s) {
    SceneAnswer r{models.scenes[s].scene_name, 0.0, false, std::nullopt, true, std::nullopt};
    const auto best = std::find_if(instances.begin(), instances.end(),
                                   [&](const auto& i) { return i.scene == static_cast<int>(s); });
    if (best != instances.end()) {
      r.confidence = best->confidence;
      r.complete = best->missing.empty();
    }
    out.push_back(r);
  }
  return out;
}

std::vector<ObjectId> sceneObjects(const ism::SceneModelSet& models,
                                   const IdentityCatalogue& catalogue, int scene) {
  std::set<ObjectId> out;
  for (const ism::Ism& ism : models.scenes.at(static_cast<std::size_t>(scene)).isms)
    for (const ism::IsmMember& m : ism.members)
      if (!m.isChildIsm()) out.insert(catalogue.objectOfModel(m.object));
  return {out.begin(), out.end()};
}

std::vector<ObjectId> sceneObjects(const ism::SceneModelSet& models,
                                   const IdentityCatalogue& catalogue) {
  std::set<ObjectId> out;
  for (std::size_t s = 0; s < models.scenes.size(); ++s)
    for (const ObjectId o : sceneObjects(models, catalogue, static_cast<int>(s))) out.insert(o);
  return {out.begin(), out.end()};
}

}  // namespace asr
