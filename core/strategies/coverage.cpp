// coverage: the strongest relation-free search we have, the fair opponent of ASR
// (docs/strategies.md, "coverage"). It uses no relation and no object pose: only the map, the
// furniture's support surfaces, the robot and the scene models' list of objects.
//  1. It looks from where it starts (as ASR does).
//  2. Its plan (core/asr/surface_coverage.h): every support surface of any size sampled, each
//     sample a target from each of its four sides; the candidate views of the uninformed tour's
//     grid (base position, heading, PTU view) with the footprint of the detector's view pair.
//     Three passes of greedy set cover by single views, each view adding at least one unit:
//     every sample of a coarser grid (kFirstPassSpacing) from some side, then every fine sample
//     from some side, then every remaining (fine sample, side). Objects are mostly seen from
//     more than one side, so the first pass finds most of them at a fraction of the views.
//  3. Its order: each pass's views grouped by base pose into stops, the stops ordered by nearest
//     neighbour and 2-opt (core/strategies/tour.h) from where the pass before ended, the views
//     of a stop by nearest neighbour in (pan, tilt).
//  4. At each view it detects every type still missing; a planned view whose targets earlier
//     looks (from where the robot really stood) already saw is skipped.
// It stops when every object of every scene model is found (all_scenes_recognized or
// all_objects_found) or its plan is done (surfaces_covered).
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "core/asr/scene_answers.h"
#include "core/asr/surface_coverage.h"
#include "core/episode/episode.h"
#include "core/geometry/angles.h"
#include "core/robot/kinematics.h"
#include "core/strategies/registry.h"
#include "core/strategies/tour.h"

namespace asr {
namespace {

// The first pass's sample spacing (m): coarser than the targets' 0.25 m, so a few views see
// every surface from some side before the fine passes fill the gaps. Chosen on C1 and C2 `shift`
// and `group` variants of seed 7 (docs/strategies.md), not on the evaluation's seed 1.
constexpr double kFirstPassSpacing = 0.45;

// The ball a view must hold around a sample for a detector that needs the whole box in view
// (m), where half the box suffices with UninformedSearchParams' 0.1 m. Chosen on 40 C2 and C1
// `shift` variants of seed 7 with the `original` detector (docs/strategies.md).
constexpr double kWholeBoxRadius = 0.12;

struct PlannedView {
  RobotConfiguration goal;
  std::vector<int> targets;  // ascending
};

// Greedy set cover by single candidate views, each adding at least one unit not covered yet:
// units are samples (a target t counts for sample t / 4, any side) or targets. `covered` holds
// the targets covered so far and is updated.
std::vector<const CandidateView*> cover(const CandidateViews& views, bool by_sample,
                                        std::vector<bool>& covered) {
  std::vector<bool> unit(covered.size(), false);
  for (std::size_t t = 0; t < covered.size(); ++t)
    if (covered[t]) unit[by_sample ? t / 4 : t] = true;
  std::vector<const CandidateView*> chosen;
  for (;;) {
    const CandidateView* best = nullptr;
    int best_gain = 0;
    for (const CandidateView& v : views.views) {
      int gain = 0;
      int last = -1;  // targets are ascending, so a sample's sides are adjacent
      for (const int t : v.targets) {
        const int u = by_sample ? t / 4 : t;
        if (u != last && !unit[u]) ++gain;
        last = u;
      }
      if (gain > best_gain) best_gain = gain, best = &v;
    }
    if (best == nullptr) return chosen;
    for (const int t : best->targets) unit[by_sample ? t / 4 : t] = true, covered[t] = true;
    chosen.push_back(best);
  }
}

// The chosen views as stops (same base pose) in tour order from `start`, each stop's views by
// nearest neighbour in (pan, tilt) from the PTU's rest.
std::vector<PlannedView> orderViews(const std::vector<const CandidateView*>& chosen,
                                    const RobotConfiguration& start) {
  std::vector<std::vector<const CandidateView*>> stops;
  for (const CandidateView* v : chosen) {
    auto same = std::find_if(stops.begin(), stops.end(), [&](const auto& stop) {
      return stop.front()->position_W == v->position_W && stop.front()->heading == v->heading;
    });
    if (same == stops.end())
      stops.push_back({v});
    else
      same->push_back(v);
  }
  const auto n = static_cast<Eigen::Index>(stops.size());
  Eigen::MatrixXd cost(n + 1, n + 1);
  const auto positionOf = [&](Eigen::Index i) {
    return i == 0 ? Eigen::Vector2d(start.x, start.y) : stops[i - 1].front()->position_W;
  };
  for (Eigen::Index a = 0; a <= n; ++a)
    for (Eigen::Index b = 0; b <= n; ++b) cost(a, b) = (positionOf(a) - positionOf(b)).norm();

  std::vector<PlannedView> out;
  for (const int stop : shortTour(cost)) {
    std::vector<const CandidateView*> left = stops[stop - 1];
    PanTilt at{0, 0};
    while (!left.empty()) {
      auto next = std::min_element(left.begin(), left.end(), [&](const auto* a, const auto* b) {
        return std::hypot(a->view.pan - at.pan, a->view.tilt - at.tilt) <
               std::hypot(b->view.pan - at.pan, b->view.tilt - at.tilt);
      });
      const CandidateView& v = **next;
      out.push_back(
          {{v.position_W.x(), v.position_W.y(), v.heading, v.view.pan, v.view.tilt}, v.targets});
      at = v.view;
      left.erase(next);
    }
  }
  return out;
}

class Coverage : public Strategy {
 public:
  explicit Coverage(const StrategyInputs& in)
      : catalogue_(in.catalogue),
        world_(in.world),
        models_(in.models),
        recognizer_(in.models, in.params.recognition),
        required_confidence_(in.params.required_scene_confidence),
        params_(coverageParams(in.us, in.detector)),
        targets_(surfaceTargets(in.world.world, params_)),
        seen_(static_cast<std::size_t>(targets_.count()), false) {
    for (const ObjectId o : sceneObjects(models_, *catalogue_)) missing_.insert(o);
  }

  Action next(const Episode& episode) override {
    const LookResult* last = episode.lastLook();
    if (last != nullptr) learnFrom(*last);
    if (missing_.empty()) return stopWithEverythingFound(*this, required_confidence_);
    if (last == nullptr) return Action::lookAt({std::nullopt, typesOf(*catalogue_, missing_)});
    if (!planned_) {
      plan(episode.map(), episode.configuration());
      planned_ = true;
    }
    while (next_ < plan_.size()) {
      const PlannedView& v = plan_[next_++];
      const bool adds =
          std::any_of(v.targets.begin(), v.targets.end(), [&](int t) { return !seen_[t]; });
      if (adds) return Action::lookAt({v.goal, typesOf(*catalogue_, missing_)});
    }
    return stopWithAnswerSoFar(*this, RunOutcome::SurfacesCovered);
  }

  Answer answerSoFar() const override {
    Answer answer;
    answer.found = found_;
    answer.scenes = recogniseScenes(models_, *catalogue_, recognizer_, found_);
    return answer;
  }

 private:
  std::shared_ptr<const IdentityCatalogue> catalogue_;
  KnownWorld world_;
  const ism::SceneModelSet& models_;
  ism::Recognizer recognizer_;
  double required_confidence_;
  UninformedSearchParams params_;
  SurfaceTargets targets_;
  std::vector<bool> seen_;  // per target: seen by a look from where the robot really stood
  std::set<ObjectId> missing_;
  std::vector<Detection> found_;
  std::vector<PlannedView> plan_;
  std::size_t next_ = 0;
  bool planned_ = false;

  // The tour's planning settings with every view that adds a target kept (any surface, however
  // small) and the footprint of the detector's rule; the rest as UninformedSearchParams sets them.
  static UninformedSearchParams coverageParams(UninformedSearchParams p,
                                               const DetectorModel& detector) {
    p.min_new_targets = 1;
    if (detector.min_inside_fraction >= 1) p.object_radius = kWholeBoxRadius;
    return p;
  }

  // The three passes, each toured from where the one before ends: coarse samples from some
  // side, then fine samples from some side, then every remaining (fine sample, side).
  void plan(const OccupancyGrid& floor, const RobotConfiguration& at) {
    UninformedSearchParams coarse_params = params_;
    coarse_params.surface_sample_spacing = kFirstPassSpacing;
    const SurfaceTargets coarse = surfaceTargets(world_.world, coarse_params);
    const Eigen::Vector2d start(at.x, at.y);
    const CandidateViews coarse_views = candidateViews(world_, floor, start, coarse, params_);
    const CandidateViews fine_views = candidateViews(world_, floor, start, targets_, params_);
    const auto append = [&](const std::vector<const CandidateView*>& chosen) {
      const RobotConfiguration from = plan_.empty() ? at : plan_.back().goal;
      for (PlannedView& v : orderViews(chosen, from)) plan_.push_back(std::move(v));
    };
    std::vector<bool> coarse_covered(static_cast<std::size_t>(coarse.count()), false);
    append(cover(coarse_views, true, coarse_covered));
    // What the first pass's views see of the fine targets, from their real cameras.
    std::vector<bool> covered(static_cast<std::size_t>(targets_.count()), false);
    for (PlannedView& v : plan_) {
      v.targets =
          targetsSeenBy(targets_, cameraPoses(world_.robot.mount, v.goal), world_.robot.frustum);
      for (const int t : v.targets) covered[t] = true;
    }
    append(cover(fine_views, true, covered));
    append(cover(fine_views, false, covered));
  }

  void learnFrom(const LookResult& look) {
    if (!look.detected) return;
    for (const int t : targetsSeenBy(targets_, look.cameras, world_.robot.frustum)) seen_[t] = true;
    for (const Detection& d : look.detection.detections)
      if (missing_.erase(d.object) > 0) found_.push_back(d);
  }
};

}  // namespace

std::unique_ptr<Strategy> makeCoverage(const StrategyInputs& in, const GroundTruth*) {
  return std::make_unique<Coverage>(in);
}

}  // namespace asr
