#pragma once
// What a run asks and what it knows of each scene before looking (docs/asr-loop.md, "Questions
// and answers"): the scenes of the question, where the demonstrations showed the scenes' objects,
// and the presence belief's model of every scene.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/asr/presence_belief.h"
#include "core/episode/identity_catalogue.h"
#include "core/ism/ism_model.h"

namespace asr {

// The indices of the scenes `find` names, ascending; every scene when `find` is empty. Throws
// std::invalid_argument naming an unknown scene and the known ones.
std::vector<int> questionScenes(const ism::SceneModelSet& models,
                                const std::vector<std::string>& find);

// Every position (world frame, m) at which the demonstrations of `scene` show each of its
// objects; empty when the models keep no demonstrations.
std::map<ObjectId, std::vector<Eigen::Vector3d>> demonstratedPositions(
    const ism::SceneModelSet& models, const IdentityCatalogue& catalogue, int scene);

// Per scene (in model order), demonstratedPositions.
using DemonstratedPositions = std::map<ObjectId, std::vector<Eigen::Vector3d>>;
std::vector<DemonstratedPositions> demonstratedPositions(const ism::SceneModelSet& models,
                                                         const IdentityCatalogue& catalogue);

// The belief's model of every scene (in model order): its leaf objects with their types and its
// place prior over `samples_W` (scenePlacePrior from its `demonstrated` positions, with
// `radius` and `demonstration_weight`).
std::vector<SceneEvidenceModel> sceneEvidenceModels(
    const ism::SceneModelSet& models, const IdentityCatalogue& catalogue,
    const std::vector<DemonstratedPositions>& demonstrated,
    const std::vector<Eigen::Vector3d>& samples_W, double radius, double demonstration_weight);

}  // namespace asr
