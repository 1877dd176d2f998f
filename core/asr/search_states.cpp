// The states of the OBJECT_SEARCH sub-machine (paper Sec. VI-B; docs/original-system.md, State
// thresholds). Their shared state is ctx.search (core/asr/object_search.h).
#include <algorithm>
#include <sstream>

#include "core/asr/asr_states.h"
#include "core/asr/detection_filter.h"
#include "core/asr/nbv_retries.h"
#include "core/asr/prediction_cloud.h"
#include "core/asr/seen_lines.h"
#include "core/asr/step_record.h"
#include "core/asr/view_aiming.h"

namespace asr {
namespace {

// "type/id, type/id" of `objects`, for the log.
std::string joined(const IdentityCatalogue& catalogue, const std::vector<ObjectId>& objects) {
  std::string s;
  for (const ObjectId o : objects) s += (s.empty() ? "" : ", ") + catalogue.objectName(o);
  return s;
}

}  // namespace

// Lines of sight are attached when the cloud is built (POSE_PREDICTION); here every stored view
// is replayed on it (updateSet per view), and objects with nearly all lines retired leave it.
Outcome nbvSetPointCloud(LoopContext& ctx) {
  nbv::PredictedPoses& cloud = ctx.search.cloud();
  const int retired =
      ctx.memory.replayOn(cloud, boxSizesOf(cloud, ctx.model.catalogue), ctx.model.params.seen_test,
                          ctx.model.params.nbv, ctx.occluders());
  const auto removed = dropExhaustedObjects(cloud, ctx.model.params.too_many_deactivated_ratio);
  ctx.search.resetAttempts(ctx.model.params.remaining_attempts);
  std::ostringstream note;
  note << ctx.memory.views().size() << " stored views retired " << retired << " lines";
  if (!removed.empty()) note << "; dropped " << joined(ctx.model.catalogue, removed);
  note << "; " << cloud.lineCounts().active << " lines active";
  ctx.detail = note.str();
  return cloud.size() == 0 ? Outcome::TooManyDeactivatedLines : Outcome::PointCloudSet;
}

// Algorithm 1 from the current configuration; the object set loses the types already searched
// at a stored view equal to the NBV (filter_viewports).
Outcome nbvCalculation(LoopContext& ctx) {
  if (ctx.questionAnswered()) {  // the last look judged the last open scene absent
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
  const nbv::PredictedPoses& cloud = ctx.search.cloud();
  nbv::NbvProblem problem;
  problem.poses = cloud;
  problem.current = ctx.ep().configuration();
  problem.map = ctx.ep().map();
  problem.inflated_map = ctx.inflated_map;
  problem.params = ctx.model.params.nbv;
  problem.occluders = ctx.occluders();
  ++ctx.nbv_estimates;
  if (ctx.model.callbacks.on_nbv_problem)
    ctx.log.clock().offClock(
        [&] { ctx.model.callbacks.on_nbv_problem(ctx.nbv_estimates, problem); });
  int retries = 0;
  nbv::NbvResult estimate =
      estimateWithRetries(problem, ctx.model.view_index, ctx.model.params.nbv_retries, retries);
  const nbv::RatedView& best = estimate.best;
  // The original's threshold is on the unnormalised utility sum its NBV service reports
  // (docs/original-system.md, NBV utility), whatever the reward's normalisation.
  if (!estimate.found || best.utility_sum < ctx.model.params.min_utility_for_moving) {
    ctx.detail = estimate.found
                     ? "utility sum " + std::to_string(best.utility_sum) + " below the minimum"
                     : "no view sees any active line";
    return Outcome::NoNbvFound;
  }
  bool aimed = false;
  if (ctx.model.params.aim_views) {
    if (auto v = aimAtPredictions(problem, estimate)) {
      estimate.best = std::move(*v);
      aimed = true;
    }
  }
  const std::vector<TypeId> chosen = typeIdsOf(cloud, best.types);
  std::vector<TypeId> types =
      ctx.model.params.filter_viewports
          ? ctx.memory.unsearchedTypes(best.X_WP, chosen, ctx.model.params.viewport_distance,
                                       ctx.model.params.viewport_angle)
          : chosen;
  const Eigen::Vector3d p = best.X_WP.translation();
  std::ostringstream note;
  note << "view (" << p.x() << ", " << p.y() << ", " << p.z() << ") for " << ctx.names(chosen)
       << ", utility " << best.utility << ", reward " << best.reward << ", "
       << estimate.candidates_rated << " candidates" << (aimed ? ", aimed" : "");
  if (retries > 0) note << ", start spacing " << problem.params.start_spacing << " m";
  auto shared = std::make_shared<const nbv::NbvResult>(std::move(estimate));
  ctx.search.chooseView(shared, std::move(types));
  if (ctx.search.viewTypes().empty()) {
    ctx.search.retireAtNbvNext();
    ctx.detail = note.str() + "; already searched there";
    return Outcome::ViewAlreadySearched;
  }
  StepRecord step;
  step.catalogue = ctx.model.shared_catalogue;
  step.before = ctx.ep().configuration();
  step.cameras_before = ctx.ep().cameras();
  step.nbv_parameters = ctx.model.nbv_parameters;
  step.nbv = std::move(shared);
  step.searched_types = ctx.search.viewTypes();
  step.predictions = std::make_shared<const nbv::PredictedPoses>(cloud);
  step.occluders = problem.occluders;
  step.widened_by = ctx.cloud_widened_by;
  step.seen_from_nbv = posesSeenFromNbv(cloud, *step.nbv, ctx.model.params.nbv);
  ctx.pending_step = std::move(step);
  ctx.detail = note.str();
  return Outcome::FoundNextBestView;
}

// Navigation and PTU; a view the robot cannot reach is retired at the NBV instead of detected.
Outcome moveToView(LoopContext& ctx, const MoveResult& m) {
  std::ostringstream note;
  note << "drove " << m.distance_m << " m in " << m.duration_s << " s";
  if (m.status != MoveStatus::Reached) {
    ctx.search.retireAtNbvNext();
    ctx.pending_step.reset();
    ctx.detail = note.str() + "; failed: " + m.message;
    return Outcome::MoveFailed;
  }
  ctx.detail = note.str();
  return Outcome::Reached;
}

// Detection of the NBV's object set at the reached view. A new object ends OBJECT_SEARCH.
Outcome searchDetection(LoopContext& ctx, const DetectionResult& r) {
  const std::vector<TypeId>& types = ctx.search.viewTypes();
  ctx.recordView(types);
  const FilteredDetections in_view = keepInViewPair(
      r.detections, ctx.ep().cameras(), ctx.model.params.nbv.frustum, ctx.model.catalogue);
  std::vector<Detection> searched;
  for (const auto& d : in_view.kept)
    if (std::find(types.begin(), types.end(), ctx.model.catalogue.typeOf(d.object)) != types.end())
      searched.push_back(d);
  const std::vector<Detection> added = ctx.addFound(searched);

  return ctx.finishDetection(State::SearchDetection, types, r, in_view, added);
}

// Sec. VI-B: updateSet(V_C) retires the lines the current view looked along (seen_test: for
// poses whose whole box it saw, or whose centre); if that retires none, update_fallback:
// updateSet(V_C) on the poses' centres, or the paper's updateSet(V_N) (seen_lines.h). Views that
// were not searched (unreachable, or searched before) retire at the NBV, updateSet(V_N). A view
// retiring nothing uses up an attempt (remaining_attempts); objects with too many retired lines
// leave the cloud, and an empty cloud or no attempts left discards the instance.
Outcome nbvUpdatePointCloud(LoopContext& ctx) {
  const nbv::RatedView& best = ctx.search.view().best;
  nbv::PredictedPoses& cloud = ctx.search.cloud();
  const bool at_nbv = ctx.search.takeRetireAtNbv();
  const std::vector<int> types = at_nbv ? best.types : typeIndices(cloud, ctx.search.viewTypes());
  int retired = 0;
  std::string where = "the NBV";
  const std::vector<OrientedBox> occluders = ctx.occluders();
  if (at_nbv) {
    retired = cloud.updateSet(best.X_WP, types, ctx.model.params.nbv, occluders).deactivated;
  } else {
    retired =
        retireAfterSearch(cloud, ctx.ep().cameras().X_WP, best.X_WP, types,
                          boxSizesOf(cloud, ctx.model.catalogue), ctx.model.params.seen_test,
                          ctx.model.params.update_fallback, ctx.model.params.nbv, occluders, where);
  }
  std::ostringstream note;
  note << "retired " << retired << " lines at " << where;
  if (retired == 0 && ctx.search.attemptsExhausted()) {
    ctx.detail = note.str() + "; no attempts left";
    return Outcome::LinesExhausted;
  }
  const auto removed = dropExhaustedObjects(cloud, ctx.model.params.too_many_deactivated_ratio);
  if (!removed.empty()) note << "; dropped " << joined(ctx.model.catalogue, removed);
  note << "; " << cloud.lineCounts().active << " lines active";
  ctx.detail = note.str();
  return cloud.size() == 0 ? Outcome::LinesExhausted : Outcome::Updated;
}

}  // namespace asr
