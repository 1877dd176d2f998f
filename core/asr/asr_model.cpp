#include "core/asr/asr_model.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

#include "core/asr/scene_answers.h"
#include "core/asr/scene_question.h"

namespace asr {
namespace {

// Poses per missing object and prediction (docs/original-system.md, Scene-instance buffer): the
// original draws importance_resampled_size instances and predicts ceil(avg_votes * factor / size)
// poses from each; greedy selection predicts from one instance, so it takes the whole count.
int posesPerPrediction(const ism::SceneModelSet& models, const AsrParameters& p) {
  const double share =
      p.instance_selection == InstanceSelection::Greedy ? 1.0 : 1.0 / p.importance_resampled_size;
  return ism::originalPoseCount(models, share, p.prediction_generation_factor);
}

std::vector<ism::ShortestPathPredictor> makePredictors(const ism::SceneModelSet& models,
                                                       const AsrParameters& p) {
  const ism::ShortestPathParams sp{posesPerPrediction(models, p)};
  std::vector<ism::ShortestPathPredictor> predictors;
  for (int s = 0; s < static_cast<int>(models.scenes.size()); ++s)
    predictors.emplace_back(models, s, sp);
  return predictors;
}

std::vector<TypeId> typesOfScenes(const std::vector<ism::ShortestPathPredictor>& predictors,
                                  const IdentityCatalogue& catalogue) {
  std::set<TypeId> types;  // ids in name order
  for (const auto& p : predictors)
    for (const auto& leaf : p.leafObjects())
      types.insert(catalogue.typeOf(catalogue.objectOfModel(leaf.type, leaf.instance)));
  return {types.begin(), types.end()};
}

}  // namespace

AsrModel::AsrModel(std::shared_ptr<const IdentityCatalogue> catalogue_, const KnownWorld& world,
                   const ism::SceneModelSet& models_, const AsrParameters& params_,
                   const AsrCallbacks& callbacks_, const DetectorModel& detector)
    : shared_catalogue(std::move(catalogue_)),
      catalogue(*shared_catalogue),
      models(models_),
      params(params_),
      callbacks(callbacks_),
      recognizer(models_, params_.recognition),
      predictors(makePredictors(models_, params_)),
      scene_types(typesOfScenes(predictors, catalogue)),
      view_index(params_.nbv),
      surfaces(supportSurfaces(world.world)),
      nbv_parameters(std::make_shared<const nbv::NbvParameters>(params_.nbv)),
      question(questionScenes(models_, params_.find)),
      demonstrated(demonstratedPositions(models_, catalogue)),
      surface_targets(surfaceTargets(world.world, UninformedSearchParams{})),
      camera_frustum(world.robot.frustum),
      presence{params_.presence_prior, std::max(params_.look_miss_probability, detector.miss_rate),
               params_.unmatched_likelihood},
      scene_evidence(sceneEvidenceModels(models_, catalogue, demonstrated,
                                         surface_targets.samples_W, params_.demonstration_radius,
                                         params_.demonstration_weight)) {
  if (models.scenes.empty()) throw std::invalid_argument("ASR needs at least one scene model");
}

}  // namespace asr
