#pragma once
// The boundary between the run's ids and the ISM's own tables on the recognition side
// (predictions: core/asr/prediction.h), and the scenes a set of found objects shows: passive
// recognition (paper Sec. IV) of every scene model on the objects, for strategies that search
// without recognising as they go (US, nearest-surface) and answer once at the end.

#include <vector>

#include "core/episode/answer.h"
#include "core/episode/identity_catalogue.h"
#include "core/ism/ism_model.h"
#include "core/ism/recognizer.h"

namespace asr {

// The recogniser's input from found objects: the models' (type, instance) indices of each, the
// one mapping from the catalogue into the ISM's tables (objects no scene contains are left out).
std::vector<ism::Observation> observationsOf(const std::vector<Detection>& found,
                                             const IdentityCatalogue& catalogue);

// The best instance of every scene model (in model order) recognised from `found`: its
// confidence and whether it is complete (0 and false for a scene with no instance).
std::vector<SceneAnswer> recogniseScenes(const ism::SceneModelSet& models,
                                         const IdentityCatalogue& catalogue,
                                         const ism::Recognizer& recognizer,
                                         const std::vector<Detection>& found);

// Every leaf object of every scene model, ascending.
std::vector<ObjectId> sceneObjects(const ism::SceneModelSet& models,
                                   const IdentityCatalogue& catalogue);
// Every leaf object of scene model `scene`, ascending.
std::vector<ObjectId> sceneObjects(const ism::SceneModelSet& models,
                                   const IdentityCatalogue& catalogue, int scene);

}  // namespace asr
