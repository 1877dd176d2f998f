#pragma once
// What one ASR run builds once and never changes (docs/asr-loop.md): the catalogue, models and
// parameters it was made with, the recogniser, one pose predictor per scene, the types searched
// at the start, the NBV's view index and shared parameters, and the support surfaces. The state
// that changes as the run goes is LoopContext's (core/asr/loop_context.h).

#include <memory>
#include <vector>

#include "core/asr/asr_loop.h"
#include "core/asr/asr_parameters.h"
#include "core/asr/presence_belief.h"
#include "core/asr/scene_question.h"
#include "core/asr/surface_coverage.h"
#include "core/episode/identity_catalogue.h"
#include "core/ism/ism_model.h"
#include "core/ism/recognizer.h"
#include "core/ism/shortest_path_predictor.h"
#include "core/nbv/nbv_parameters.h"
#include "core/nbv/view_index.h"
#include "core/world/detector_model.h"
#include "core/world/known_world.h"
#include "core/world/support_surfaces.h"

namespace asr {

struct AsrModel {
  // `models`, `params` and `callbacks` must outlive the model. Throws std::invalid_argument for
  // models without a scene or a question naming a scene the models lack.
  AsrModel(std::shared_ptr<const IdentityCatalogue> catalogue, const KnownWorld& world,
           const ism::SceneModelSet& models, const AsrParameters& params,
           const AsrCallbacks& callbacks, const DetectorModel& detector);

  std::shared_ptr<const IdentityCatalogue> shared_catalogue;  // shared with records and report
  const IdentityCatalogue& catalogue;
  const ism::SceneModelSet& models;
  const AsrParameters& params;
  const AsrCallbacks& callbacks;
  ism::Recognizer recognizer;
  std::vector<ism::ShortestPathPredictor> predictors;  // one per scene, index = scene
  std::vector<TypeId> scene_types;       // every type of every scene, sorted: the first search
  nbv::ViewIndex view_index;             // of params.nbv: built once, used by every NBV estimate
  std::vector<SupportSurface> surfaces;  // of the known world: where predictions are placed
  std::shared_ptr<const nbv::NbvParameters> nbv_parameters;  // params.nbv, shared by step records
  std::vector<int> question;  // the scenes to decide (params.find; every scene when empty)
  // Per scene, where its demonstrations showed each object (empty for models without them).
  std::vector<DemonstratedPositions> demonstrated;
  // Points on the support surfaces, each seen from four sides: what the direct search covers and
  // where the presence belief places scenes.
  SurfaceTargets surface_targets;
  FrustumParams camera_frustum;  // the robot's cameras', for what a look holds
  // The presence belief's settings (its miss chance at least the detector's miss rate) and
  // every scene's model.
  PresenceSettings presence;
  std::vector<SceneEvidenceModel> scene_evidence;
};

}  // namespace asr
