// The states of the DIRECT_SEARCH sub-machine (core/asr/direct_search.h; docs/asr-loop.md,
// "Direct search"): the next view at uncovered support surfaces, the move there and a detection
// of every missing type. A new object goes back to SCENE_RECOGNITION, and so to indirect search.
#include <algorithm>
#include <sstream>

#include "core/asr/asr_states.h"
#include "core/asr/detection_filter.h"

namespace asr {
namespace {

// The time one detection of every missing object's type takes, s.
double detectionSeconds(const LoopContext& ctx, const std::vector<TypeId>& types) {
  double s = 0;
  for (const TypeId t : types) s += ctx.model.catalogue.type(t).detection_runtime_s;
  return s;
}

}  // namespace

std::vector<TypeId> soughtTypes(const LoopContext& ctx) {
  return typesOf(ctx.model.catalogue, ctx.soughtObjects());
}

Outcome directSearch(LoopContext& ctx) {
  if (ctx.questionAnswered()) {
    ctx.detail = ctx.answerNote();
    return Outcome::QuestionAnswered;
  }
  if (ctx.ep().views() >= ctx.ep().budget().max_views) {
    ctx.detail = std::to_string(ctx.ep().views()) + " views reached";
    return Outcome::ViewLimit;
  }
  if (ctx.log.simNow() >= ctx.ep().budget().time_limit_s) {
    ctx.detail = std::to_string(ctx.log.simNow()) + " s of simulated time reached";
    return Outcome::TimeLimit;
  }
  DirectSearch& direct = *ctx.direct;
  const std::vector<ObjectId> missing = ctx.soughtObjects();
  const std::vector<TypeId> types = soughtTypes(ctx);
  ctx.direct_view = direct.next(ctx.ep().map(), ctx.ep().configuration(), missing,
                                detectionSeconds(ctx, types), ctx.absenceBonus());
  std::ostringstream note;
  note << direct.coveredTargets() << " of " << direct.targetCount() << " surface targets covered";
  if (!ctx.direct_view) {
    ctx.detail = note.str() + "; no view adds enough";
    return Outcome::SurfacesCovered;
  }
  const DirectView& v = *ctx.direct_view;
  note << "; view (" << v.goal.x << ", " << v.goal.y << ") adds " << v.new_targets << " (weight "
       << v.weighted_gain << ") in " << v.cost_s << " s for " << ctx.names(types);

  StepRecord step;
  step.catalogue = ctx.model.shared_catalogue;
  step.before = ctx.ep().configuration();
  step.cameras_before = ctx.ep().cameras();
  step.nbv_parameters = ctx.model.nbv_parameters;
  nbv::NbvResult view;
  view.found = true;
  view.best.configuration = v.goal;
  view.best.X_WP = cameraPoses(ctx.model.params.nbv.mount, v.goal).X_WP;
  step.nbv = std::make_shared<const nbv::NbvResult>(std::move(view));
  step.searched_types = types;
  step.predictions = std::make_shared<const nbv::PredictedPoses>();
  step.direct_search = true;
  step.promising_W = direct.promisingSamples(missing);
  step.uncovered_W = direct.uncoveredSamples();
  ctx.pending_step = std::move(step);
  ctx.detail = note.str();
  return Outcome::FoundView;
}

Outcome directMove(LoopContext& ctx, const MoveResult& m) {
  std::ostringstream note;
  note << "drove " << m.distance_m << " m in " << m.duration_s << " s";
  if (m.status != MoveStatus::Reached) {
    ctx.direct->retireUnreachable(ctx.direct_view->index);
    ctx.pending_step.reset();
    ctx.detail = note.str() + "; failed: " + m.message;
    return Outcome::MoveFailed;
  }
  ctx.detail = note.str();
  return Outcome::Reached;
}

Outcome directDetection(LoopContext& ctx, const DetectionResult& r) {
  const std::vector<TypeId> types = soughtTypes(ctx);
  ctx.recordView(types);
  ctx.direct->markSearched(ctx.direct_view->index);
  const FilteredDetections in_view = keepInViewPair(
      r.detections, ctx.ep().cameras(), ctx.model.params.nbv.frustum, ctx.model.catalogue);
  const std::vector<Detection> added = ctx.addFound(in_view.kept);
  return ctx.finishDetection(State::DirectSearch, types, r, in_view, added);
}

}  // namespace asr
