// The states of the OBJECT_SEARCH sub-machine (paper Sec. VI-B; docs/original-system.md, State thresholds).
#include <algorithm>
#include <sstream>

#include "core/asr/asr_states.h"
#include "core/asr/prediction_cloud.h"
#include "core/asr/seen_lines.h"
#include "core/asr/view_aiming.h"

namespace asr {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

std::vector<std::string> typeNames(const nbv::PredictedPoses& cloud, const std::vector<int>& types) {
  std::vector<std::string> names;
  for (int t : types) names.push_back(cloud.types().at(t).name);
  return names;
}

}  // namespace

// Lines of sight are attached when the cloud is built (POSE_PREDICTION); here every stored view
// is replayed on it (updateSet per view), and objects with nearly all lines retired leave it.
Outcome nbvSetPointCloud(LoopContext& ctx) {
  const int retired =
      ctx.memory.replayOn(ctx.cloud, boxSizesOf(ctx.cloud, ctx.scenario), ctx.params.nbv);
  const auto removed = dropExhaustedObjects(ctx.cloud, ctx.params.too_many_deactivated_ratio);
  ctx.attempts_left = ctx.params.remaining_attempts;
  std::ostringstream note;
  note << ctx.memory.views().size() << " stored views retired " << retired << " lines";
  if (!removed.empty()) note << "; dropped " << joined(removed);
  note << "; " << ctx.cloud.lineCounts().active << " lines active";
  ctx.detail = note.str();
  return ctx.cloud.size() == 0 ? Outcome::TooManyDeactivatedLines : Outcome::PointCloudSet;
}

// Algorithm 1 from the current configuration; the object set loses the types already searched
// at a stored view equal to the NBV (filter_viewports).
Outcome nbvCalculation(LoopContext& ctx) {
  if (static_cast<int>(ctx.report.views.size()) >= ctx.params.max_views) {
    ctx.detail = std::to_string(ctx.report.views.size()) + " views reached";
    return Outcome::ViewLimit;
  }
  if (ctx.log.simNow() >= ctx.params.time_limit_s) {
    ctx.detail = std::to_string(ctx.log.simNow()) + " s of simulated time reached";
    return Outcome::TimeLimit;
  }
  nbv::NbvProblem problem{ctx.cloud, {}, ctx.robot.configuration(), ctx.robot.occupancyGrid(),
                          ctx.params.nbv};
  ctx.nbv = nbv::estimateNbv(problem, ctx.view_index);
  // The first grid of Algorithm 1 is coarse (1 m): a small patch of good positions, e.g. between
  // a table and the inflated obstacles around it, can fall between its points. Before giving up,
  // the estimate is repeated with the start spacing halved, twice at most (1 -> 0.25 m with the
  // defaults; finer whole-map grids would cost seconds).
  int retries = 0;
  while (!ctx.nbv->found && problem.params.spacing_rule == nbv::SpacingRule::Doubling &&
         retries < 2 && problem.params.start_spacing / 2 >= problem.params.min_spacing) {
    problem.params.start_spacing /= 2;
    ctx.nbv = nbv::estimateNbv(problem, ctx.view_index);
    ++retries;
  }
  const nbv::RatedView& best = ctx.nbv->best;
  if (!ctx.nbv->found || best.utility < ctx.params.min_utility_for_moving) {
    ctx.detail = ctx.nbv->found ? "utility " + std::to_string(best.utility) + " below the minimum"
                                : "no view sees any active line";
    return Outcome::NoNbvFound;
  }
  bool aimed = false;
  if (ctx.params.aim_views) {
    if (auto v = aimAtPredictions(problem, *ctx.nbv)) {
      ctx.nbv->best = std::move(*v);
      aimed = true;
    }
  }
  const std::vector<std::string> chosen = typeNames(ctx.cloud, best.types);
  ctx.nbv_types = ctx.params.filter_viewports
                      ? ctx.memory.unsearchedTypes(best.X_WP, chosen, ctx.params.viewport_distance,
                                                   ctx.params.viewport_angle)
                      : chosen;
  const Eigen::Vector3d p = best.X_WP.translation();
  std::ostringstream note;
  note << "view (" << p.x() << ", " << p.y() << ", " << p.z() << ") for " << joined(chosen)
       << ", utility " << best.utility << ", reward " << best.reward << ", "
       << ctx.nbv->candidates_rated << " candidates" << (aimed ? ", aimed" : "");
  if (retries > 0) note << ", start spacing " << problem.params.start_spacing << " m";
  if (ctx.nbv_types.empty()) {
    ctx.update_at_nbv = true;
    ctx.detail = note.str() + "; already searched there";
    return Outcome::ViewAlreadySearched;
  }
  StepRecord step;
  step.before = ctx.robot.configuration();
  step.cameras_before = ctx.robot.cameraPoses();
  step.nbv = ctx.nbv;
  step.searched_types = ctx.nbv_types;
  step.predictions = ctx.cloud;
  ctx.pending_step = std::move(step);
  ctx.detail = note.str();
  return Outcome::FoundNextBestView;
}

// Navigation and PTU; a view the robot cannot reach is retired at the NBV instead of detected.
Outcome moveToView(LoopContext& ctx) {
  const MoveResult m = ctx.robot.moveTo(ctx.nbv->best.configuration);
  ctx.report.distance_m += m.distance_m;
  ctx.path_W.emplace_back(m.reached.x, m.reached.y);
  std::ostringstream note;
  note << "drove " << m.distance_m << " m in " << m.duration_s << " s";
  if (m.status != MoveStatus::Reached) {
    ctx.update_at_nbv = true;
    ctx.pending_step.reset();
    ctx.detail = note.str() + "; failed: " + m.message;
    return Outcome::MoveFailed;
  }
  ctx.detail = note.str();
  return Outcome::Reached;
}

// Detection of the NBV's object set at the reached view. A new object ends OBJECT_SEARCH.
Outcome searchDetection(LoopContext& ctx) {
  const DetectionResult r = ctx.robot.detect(ctx.nbv_types);
  ctx.recordView(ctx.nbv->best.configuration, ctx.nbv_types, r);
  std::vector<Detection> searched;
  for (const auto& d : r.detections)
    if (std::find(ctx.nbv_types.begin(), ctx.nbv_types.end(), d.type) != ctx.nbv_types.end())
      searched.push_back(d);
  const std::vector<Detection> added = ctx.addFound(searched);

  if (ctx.pending_step) {
    StepRecord& step = *ctx.pending_step;
    step.step = ++ctx.steps;
    step.state = stateName(State::SearchDetection);
    step.sim_time_s = ctx.log.simNow();
    step.wall_time_s = ctx.log.wallNow();
    step.reached = ctx.robot.configuration();
    step.cameras_reached = ctx.robot.cameraPoses();
    step.path_W = ctx.path_W;
    step.detected = r.detections;
    step.found = ctx.report.found;
  }
  std::string found;
  for (const auto& d : added) found += (found.empty() ? "" : ", ") + d.type + "/" + d.id;
  ctx.detail = "searched " + joined(ctx.nbv_types) + (added.empty() ? ": nothing new" : ": found " + found);
  if (!added.empty()) return Outcome::FoundObjects;  // the step is sent after recognition
  ctx.flushStep();
  return Outcome::NoObjectsFound;
}

// Sec. VI-B: updateSet(V_C) retires the lines the current view looked along (for poses whose
// whole box it saw, seen_lines.h); if lines exist but none could be retired, updateSet(V_N) at
// the NBV instead (nbv's rule on the poses' centres, so the search moves on). Views that were
// not searched (unreachable, or searched before) retire at V_N directly. A view retiring nothing
// uses up an attempt (remaining_attempts); objects with too many retired lines leave the cloud,
// and an empty cloud or no attempts left discards the instance.
Outcome nbvUpdatePointCloud(LoopContext& ctx) {
  const nbv::RatedView& best = ctx.nbv->best;
  const std::vector<int> types = ctx.update_at_nbv ? best.types : typeIndices(ctx.cloud, ctx.nbv_types);
  int retired = 0;
  std::string where = "the NBV";
  if (!ctx.update_at_nbv) {
    retired = retireLinesSeenFrom(ctx.cloud, ctx.robot.cameraPoses().X_WP, types,
                                  boxSizesOf(ctx.cloud, ctx.scenario), ctx.params.nbv);
    where = "the current view";
  }
  if (retired == 0) {
    retired = ctx.cloud.updateSet(best.X_WP, types, ctx.params.nbv).deactivated;
    if (!ctx.update_at_nbv) where = "the NBV (none at the current view)";
  }
  ctx.update_at_nbv = false;
  std::ostringstream note;
  note << "retired " << retired << " lines at " << where;
  if (retired == 0 && --ctx.attempts_left <= 0) {
    ctx.detail = note.str() + "; no attempts left";
    return Outcome::LinesExhausted;
  }
  const auto removed = dropExhaustedObjects(ctx.cloud, ctx.params.too_many_deactivated_ratio);
  if (!removed.empty()) note << "; dropped " << joined(removed);
  note << "; " << ctx.cloud.lineCounts().active << " lines active";
  ctx.detail = note.str();
  return ctx.cloud.size() == 0 ? Outcome::LinesExhausted : Outcome::Updated;
}

}  // namespace asr
