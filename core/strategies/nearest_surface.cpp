// nearest-surface: the example strategy of docs/strategies.md, and a relation-free search. It
// spreads points over every support surface (core/asr/surface_coverage.h), and at every step
// looks at the nearest point no view has covered yet, from a free base position about a metre
// from it (core/strategies/aimed_view.h), detecting every type still missing; points the
// detections' cameras saw count as covered. It stops when every object of every scene model is
// found or no point is left, and answers with the episode's world model and the scenes recognised
// in it. It uses no relation and no object pose: only the map, the furniture and the detections.
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "core/asr/scene_answers.h"
#include "core/asr/surface_coverage.h"
#include "core/episode/episode.h"
#include "core/strategies/aimed_view.h"
#include "core/strategies/registry.h"

namespace asr {
namespace {

class NearestSurface : public Strategy {
 public:
  explicit NearestSurface(const StrategyInputs& in)
      : catalogue_(in.catalogue),
        world_(in.world),
        models_(in.models),
        recognizer_(in.models, in.params.recognition),
        required_confidence_(in.params.required_scene_confidence),
        targets_(surfaceTargets(in.world.world, in.us)),
        done_(targets_.samples_W.size(), false) {
    for (const ObjectId o : sceneObjects(models_, *catalogue_)) missing_.insert(o);
  }

  Action next(const Episode& episode) override {
    if (!free_) free_ = episode.map().inflated(world_.robot.radius);
    if (const LookResult* last = episode.lastLook()) learnFrom(*last);
    if (missing_.empty()) return stopWithEverythingFound(*this, required_confidence_);
    const RobotConfiguration at = episode.configuration();
    while (const std::optional<int> sample = nearestOpenSample(at)) {
      looked_at_ = *sample;
      if (std::optional<RobotConfiguration> goal =
              viewAt(targets_.samples_W[*sample], at, *free_, world_.robot))
        return Action::lookAt({*goal, typesOf(*catalogue_, missing_)});
      done_[*sample] = true;  // no free base position sees it
    }
    return stopWithAnswerSoFar(*this, RunOutcome::SurfacesCovered);
  }

  Answer answerSoFar() const override {
    Answer answer;
    for (const ObjectEstimate& e : found_) answer.found.push_back(e.estimate);
    answer.scenes = recogniseScenes(models_, *catalogue_, recognizer_, answer.found);
    return answer;
  }

 private:
  std::shared_ptr<const IdentityCatalogue> catalogue_;
  KnownWorld world_;
  const ism::SceneModelSet& models_;
  ism::Recognizer recognizer_;
  double required_confidence_;
  SurfaceTargets targets_;
  std::vector<bool> done_;  // per sample: covered by a view, or given up
  std::set<ObjectId> missing_;
  std::vector<ObjectEstimate> found_;
  std::optional<OccupancyGrid> free_;  // the map inflated by the robot's radius
  int looked_at_ = -1;                 // the sample the last look was for

  // Marks what the last look saw; a look that failed gives its sample up.
  void learnFrom(const LookResult& look) {
    if (looked_at_ >= 0) done_[looked_at_] = true;
    if (!look.detected) return;
    for (const int t : targetsSeenBy(targets_, look.cameras, world_.robot.frustum))
      done_[t / 4] = true;
    for (const Detection& d : look.detection.detections)
      if (missing_.erase(d.object) > 0) found_.push_back({d, 1});
  }

  std::optional<int> nearestOpenSample(const RobotConfiguration& at) const {
    std::optional<int> best;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(done_.size()); ++i) {
      if (done_[i]) continue;
      const double d =
          std::hypot(targets_.samples_W[i].x() - at.x, targets_.samples_W[i].y() - at.y);
      if (d < best_d) best_d = d, best = i;
    }
    return best;
  }
};

}  // namespace

std::unique_ptr<Strategy> makeNearestSurface(const StrategyInputs& in, const GroundTruth*) {
  return std::make_unique<NearestSurface>(in);
}

}  // namespace asr
