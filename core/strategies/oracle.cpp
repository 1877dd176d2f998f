// oracle: a bound, not a search (docs/strategies.md, "The oracle"). It is given the ground truth
// (the registry's door for oracles) and looks at every object of the scene models that stands in
// the world, the nearest first, straight at its box centre from a free view along one of its
// lines of sight (core/strategies/aimed_view.h; any free view when none is), detecting every type
// still missing there. It knows which modelled objects are absent and never searches for them.
// An object the detector does not report from kMaxAttempts such views (hidden, or out of the
// frustum) is given up. It stops when every present
// object is found (all_scenes_recognized) or given up (views_exhausted). Its views are an upper
// bound on what a search that knew everything would need, within the detector's rules: a greedy
// tour, not the minimum.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "core/asr/scene_answers.h"
#include "core/episode/episode.h"
#include "core/strategies/aimed_view.h"
#include "core/strategies/registry.h"

namespace asr {
namespace {

constexpr int kMaxAttempts = 3;  // views tried per object

class Oracle : public Strategy {
 public:
  Oracle(const StrategyInputs& in, const GroundTruth& truth)
      : catalogue_(in.catalogue),
        robot_(in.world.robot),
        models_(in.models),
        recognizer_(in.models, in.params.recognition) {
    const std::vector<ObjectId> modelled = sceneObjects(models_, *catalogue_);
    for (const Detection& t : truth.objects)
      if (std::binary_search(modelled.begin(), modelled.end(), t.object)) {
        const ObjectType& type = catalogue_->type(catalogue_->typeOf(t.object));
        std::vector<Eigen::Vector3d> lines_W;
        for (const Eigen::Vector3d& l : type.lines_of_sight) lines_W.push_back(t.X_WO.linear() * l);
        Target target;
        target.object = t.object;
        target.centre_W = t.X_WO * type.boxO().center();
        target.lines_W = std::move(lines_W);
        targets_.push_back(std::move(target));
      }
  }

  Action next(const Episode& episode) override {
    if (!free_) free_ = episode.map().inflated(robot_.radius);
    if (const LookResult* last = episode.lastLook()) learnFrom(*last);
    const RobotConfiguration at = episode.configuration();
    while (true) {
      const auto open = [&](const Target& t) { return !t.found && !t.given_up; };
      if (std::none_of(targets_.begin(), targets_.end(), open)) {
        const bool all =
            std::all_of(targets_.begin(), targets_.end(), [](const Target& t) { return t.found; });
        return stopWithAnswerSoFar(
            *this, all ? RunOutcome::AllScenesRecognized : RunOutcome::ViewsExhausted);
      }
      Target* nearest = nullptr;
      double nearest_d = std::numeric_limits<double>::infinity();
      for (Target& t : targets_) {
        if (!open(t)) continue;
        const double d = std::hypot(t.centre_W.x() - at.x, t.centre_W.y() - at.y);
        if (d < nearest_d) nearest_d = d, nearest = &t;
      }
      if (std::optional<RobotConfiguration> goal = viewOf(*nearest, at)) {
        ++nearest->attempts;
        return Action::lookAt({*goal, missingTypes()});
      }
      nearest->given_up = true;  // no free view of it left
    }
  }

  Answer answerSoFar() const override {
    Answer answer;
    answer.found = found_;
    answer.scenes = recogniseScenes(models_, *catalogue_, recognizer_, found_);
    return answer;
  }

 private:
  struct Target {
    ObjectId object;
    Eigen::Vector3d centre_W;               // of its bounding box, true
    std::vector<Eigen::Vector3d> lines_W;   // its lines of sight in the world, true
    int attempts = 0;                       // views aimed at it so far
    std::vector<RobotConfiguration> views;  // along its lines, planned at the first attempt
    bool found = false;
    bool given_up = false;
  };

  std::shared_ptr<const IdentityCatalogue> catalogue_;
  const Robot& robot_;
  const ism::SceneModelSet& models_;
  ism::Recognizer recognizer_;
  std::vector<Target> targets_;
  std::vector<Detection> found_;
  std::optional<OccupancyGrid> free_;  // the map inflated by the robot's radius

  // The next view along its lines of sight (planned at the first attempt, nearest the robot
  // first), else any free view at the first attempt; nothing after kMaxAttempts or when no view
  // is free.
  std::optional<RobotConfiguration> viewOf(Target& t, const RobotConfiguration& at) const {
    if (t.attempts >= kMaxAttempts) return std::nullopt;
    if (t.attempts == 0) t.views = viewsAlong(t.centre_W, t.lines_W, at, *free_, robot_);
    if (t.attempts < static_cast<int>(t.views.size())) return t.views[t.attempts];
    if (t.attempts == 0) return viewAt(t.centre_W, at, *free_, robot_);
    return std::nullopt;
  }

  void learnFrom(const LookResult& look) {
    for (const Detection& d : look.detection.detections)
      for (Target& t : targets_)
        if (t.object == d.object && !t.found) {
          t.found = true;
          found_.push_back(d);
        }
  }

  std::vector<TypeId> missingTypes() const {
    std::vector<ObjectId> missing;
    for (const Target& t : targets_)
      if (!t.found) missing.push_back(t.object);
    return typesOf(*catalogue_, missing);
  }
};

}  // namespace

std::unique_ptr<Strategy> makeOracle(const StrategyInputs& in, const GroundTruth* truth) {
  if (truth == nullptr) throw std::invalid_argument("the oracle needs the ground truth");
  return std::make_unique<Oracle>(in, *truth);
}

}  // namespace asr
