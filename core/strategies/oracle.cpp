// oracle: a bound, not a search (docs/strategies.md, "The oracle"). It is given the ground truth
// (the registry's door for oracles): where every object stands and which objects the detector
// reports from a configuration when it neither errs nor misses. It plans the cheapest tour of
// looks that detects every object of the scene models present in the world
// (core/strategies/covering_tour.h) over candidate views aimed at those objects and at the
// midpoints of near pairs (core/strategies/aimed_view.h) and the view the robot starts in, each
// look running only the detectors of what it is to detect. A view counts for an object when the
// detector sees it from the view and from the view with the base 5 cm or 3 degrees off (as
// navigation may leave it), unless no view does. When a look misses what it was planned to
// detect (a missed detection, or the base stopping further off), it plans again from where the
// robot is, no longer counting that view for what it missed; an object missed kMaxAttempts
// times, or seen by no candidate view, is given up. It stops when every present object is found
// (all_scenes_recognized or all_objects_found) or given up (views_exhausted). Its time estimates
// are straight-line drives and turns at the base's top speeds; the episode's clock measures what
// the tour took.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/asr/scene_answers.h"
#include "core/episode/episode.h"
#include "core/episode/transition_log.h"
#include "core/geometry/angles.h"
#include "core/strategies/aimed_view.h"
#include "core/strategies/covering_tour.h"
#include "core/strategies/registry.h"

namespace asr {
namespace {

constexpr int kMaxAttempts = 3;        // planned looks at an object that did not detect it
constexpr double kPairDistance = 1.5;  // m: objects this close also get views at their midpoint

// How far off navigation may leave the base when a view is checked for robustness, and how near
// a candidate must be to a failed look to count as the same view.
constexpr double kOffPosition = 0.05;               // m, each way along x and y
constexpr double kOffHeading = 3.0 * M_PI / 180;    // rad, each way
constexpr double kSameView = 0.15;                  // m
constexpr double kSameHeading = 10.0 * M_PI / 180;  // rad
// The second chance of an object no view of the standard rings sees (m).
const std::vector<double> kCloserRings{0.45, 0.6, 0.75, 1.05, 1.35};

// The base of `c` moved by the offsets above, one at a time.
std::vector<RobotConfiguration> offsets(const RobotConfiguration& c) {
  std::vector<RobotConfiguration> out(6, c);
  out[0].x += kOffPosition, out[1].x -= kOffPosition;
  out[2].y += kOffPosition, out[3].y -= kOffPosition;
  out[4].heading = wrapToPi(c.heading + kOffHeading);
  out[5].heading = wrapToPi(c.heading - kOffHeading);
  return out;
}

// Time to go from a to b: a straight drive at top speed with the turns before and after it, and
// the PTU's move (concurrent axes). An estimate for planning only.
double travelTime(const RobotConfiguration& a, const RobotConfiguration& b, const Robot& robot) {
  const double d = std::hypot(b.x - a.x, b.y - a.y);
  double turns = std::abs(wrapToPi(b.heading - a.heading));
  if (d > 0.05) {
    const double along = std::atan2(b.y - a.y, b.x - a.x);
    turns = std::abs(wrapToPi(along - a.heading)) + std::abs(wrapToPi(b.heading - along));
  }
  const double ptu = std::max(std::abs(b.pan - a.pan) / robot.ptu.pan_speed,
                              std::abs(b.tilt - a.tilt) / robot.ptu.tilt_speed);
  return d / robot.max_linear_speed + turns / robot.max_angular_speed + ptu;
}

class Oracle : public Strategy {
 public:
  Oracle(const StrategyInputs& in, const GroundTruth& truth)
      : catalogue_(in.catalogue),
        robot_(in.world.robot),
        models_(in.models),
        recognizer_(in.models, in.params.recognition),
        required_confidence_(in.params.required_scene_confidence),
        truth_(truth) {
    if (!truth.visible_from) throw std::invalid_argument("the oracle needs the detector's rule");
    const std::vector<ObjectId> modelled = sceneObjects(models_, *catalogue_);
    for (const Detection& t : truth.objects)
      if (std::binary_search(modelled.begin(), modelled.end(), t.object)) {
        const ObjectType& type = catalogue_->type(catalogue_->typeOf(t.object));
        targets_.push_back({t.object, t.X_WO * type.boxO().center(), 0, false, false});
      }
  }

  Action next(const Episode& episode) override {
    log_.clock().resume(episode.time());
    Action action = decide(episode);
    log_.clock().suspend();
    return action;
  }

  Answer answerSoFar() const override {
    Answer answer;
    answer.found = found_;
    answer.scenes = recogniseScenes(models_, *catalogue_, recognizer_, found_);
    return answer;
  }

  StrategyLog log() const override { return log_.log(); }

 private:
  struct Target {
    ObjectId object;
    Eigen::Vector3d centre_W;  // of its bounding box, true
    int misses = 0;            // planned looks that did not detect it
    bool found = false;
    bool given_up = false;
    bool open() const { return !found && !given_up; }
  };
  struct Planned {
    std::optional<RobotConfiguration> goal;  // nothing: from where the robot stands
    std::vector<TypeId> types;
    std::vector<ObjectId> objects;  // what it is to detect
  };

  std::shared_ptr<const IdentityCatalogue> catalogue_;
  const Robot& robot_;
  const ism::SceneModelSet& models_;
  ism::Recognizer recognizer_;
  double required_confidence_;
  const GroundTruth& truth_;
  std::vector<Target> targets_;
  std::vector<Detection> found_;
  std::vector<Planned> plan_;          // the looks still to make, in order
  std::vector<ObjectId> expected_;     // what the last look was planned to detect
  std::optional<OccupancyGrid> free_;  // the map inflated by the robot's radius
  TransitionLog log_;                  // one ORACLE_PLANNING record per plan
  // Looks that were planned to detect an object and did not: not planned for it again.
  std::vector<std::pair<ObjectId, RobotConfiguration>> failed_;

  bool failedFrom(ObjectId object, const RobotConfiguration& c) const {
    return std::any_of(failed_.begin(), failed_.end(), [&](const auto& f) {
      return f.first == object && std::hypot(f.second.x - c.x, f.second.y - c.y) < kSameView &&
             std::abs(wrapToPi(f.second.heading - c.heading)) < kSameHeading;
    });
  }

  Action decide(const Episode& episode) {
    if (!free_) free_ = episode.map().inflated(robot_.radius);
    if (const LookResult* last = episode.lastLook()) learnFrom(*last);
    if (std::none_of(targets_.begin(), targets_.end(), [](const Target& t) { return t.open(); })) {
      const bool all =
          std::all_of(targets_.begin(), targets_.end(), [](const Target& t) { return t.found; });
      return all ? stopWithEverythingFound(*this, required_confidence_)
                 : stopWithAnswerSoFar(*this, RunOutcome::ViewsExhausted);
    }
    if (plan_.empty()) {
      log_.enter();
      const std::string detail = planFrom(episode.configuration());
      log_.leave("ORACLE_PLANNING", "ORACLE", "planned", "LOOK", detail);
    }
    if (plan_.empty())  // no candidate view sees an open object: they cannot be found
      return stopWithAnswerSoFar(*this, RunOutcome::ViewsExhausted);
    const Planned look = plan_.front();
    plan_.erase(plan_.begin());
    expected_ = look.objects;
    return Action::lookAt({look.goal, look.types});
  }

  Target* targetOf(ObjectId object) {
    for (Target& t : targets_)
      if (t.object == object) return &t;
    return nullptr;
  }

  void learnFrom(const LookResult& look) {
    for (const Detection& d : look.detection.detections)
      if (Target* t = targetOf(d.object); t != nullptr && !t->found) {
        t->found = true;
        found_.push_back(d);
      }
    bool missed = false;
    for (const ObjectId o : expected_)
      if (Target* t = targetOf(o); t != nullptr && !t->found) {
        missed = true;
        failed_.push_back({o, look.look.goal.value_or(look.before)});
        if (++t->misses >= kMaxAttempts) t->given_up = true;
      }
    if (missed) plan_.clear();  // plan again from where the robot stopped
    expected_.clear();
  }

  // The cheapest covering tour of the open objects from `at`; objects no candidate sees are
  // given up. At most kMaxCoverItems objects, the nearest, are planned for at once. Returns the
  // log's note: exact or greedy, looks, objects, estimated time.
  std::string planFrom(const RobotConfiguration& at) {
    std::vector<Target*> open;
    for (Target& t : targets_)
      if (t.open()) open.push_back(&t);
    std::stable_sort(open.begin(), open.end(), [&](const Target* a, const Target* b) {
      return std::hypot(a->centre_W.x() - at.x, a->centre_W.y() - at.y) <
             std::hypot(b->centre_W.x() - at.x, b->centre_W.y() - at.y);
    });
    if (open.size() > static_cast<std::size_t>(kMaxCoverItems)) open.resize(kMaxCoverItems);

    std::vector<RobotConfiguration> candidates{at};  // looking from where it stands
    const auto aimAt = [&](const Eigen::Vector3d& p) {
      const auto more = viewsAround(p, *free_, robot_);
      candidates.insert(candidates.end(), more.begin(), more.end());
    };
    for (std::size_t i = 0; i < open.size(); ++i) {
      aimAt(open[i]->centre_W);
      for (std::size_t j = i + 1; j < open.size(); ++j)
        if ((open[i]->centre_W - open[j]->centre_W).head<2>().norm() <= kPairDistance)
          aimAt((open[i]->centre_W + open[j]->centre_W) / 2);
    }

    CoverProblem problem;
    problem.items = static_cast<int>(open.size());
    problem.look_cost = truth_.detection_startup_s;
    std::vector<TypeId> group_types;
    for (const Target* t : open) {
      const TypeId type = catalogue_->typeOf(t->object);
      auto g = std::find(group_types.begin(), group_types.end(), type);
      if (g == group_types.end()) {
        group_types.push_back(type);
        problem.group_cost.push_back(catalogue_->type(type).detection_runtime_s);
        g = group_types.end() - 1;
      }
      problem.item_group.push_back(static_cast<int>(g - group_types.begin()));
    }
    const auto coversFrom = [&](const RobotConfiguration& c) {
      std::uint32_t covers = 0;
      for (const ObjectId o : truth_.visible_from(c))
        for (std::size_t i = 0; i < open.size(); ++i)
          if (open[i]->object == o && !failedFrom(o, c)) covers |= 1u << i;
      return covers;
    };
    // A view covers an object robustly when it still sees it with the base a little off, as
    // navigation leaves it; an object no view covers robustly is planned with the plain covers.
    std::vector<RobotConfiguration> views;
    std::vector<std::uint32_t> plain;
    int standing = -1;  // the index in `views` of where the robot stands, if it sees something
    std::uint32_t robust_somewhere = 0;
    // Objects no view of the rings sees (low, or tucked away) get views from rings in between.
    std::vector<std::uint32_t> candidate_covers;
    std::uint32_t seen = 0;
    for (const RobotConfiguration& c : candidates)
      seen |= candidate_covers.emplace_back(coversFrom(c));
    for (std::size_t i = 0; i < open.size(); ++i)
      if (!(seen >> i & 1u))
        for (const RobotConfiguration& c :
             viewsAround(open[i]->centre_W, *free_, robot_, kCloserRings)) {
          candidates.push_back(c);
          candidate_covers.push_back(coversFrom(c));
        }
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const RobotConfiguration& c = candidates[k];
      const std::uint32_t covers = candidate_covers[k];
      if (covers == 0) continue;
      std::uint32_t robust = covers;
      if (&c != &candidates.front())  // where it stands, nothing is off
        for (const RobotConfiguration& off : offsets(c)) robust &= coversFrom(off);
      robust_somewhere |= robust;
      if (&c == &candidates.front()) standing = static_cast<int>(views.size());
      problem.covers.push_back(robust);
      plain.push_back(covers);
      views.push_back(c);
    }
    for (std::size_t v = 0; v < views.size(); ++v)
      problem.covers[v] |= plain[v] & ~robust_somewhere;
    problem.travel.resize(static_cast<Eigen::Index>(views.size()) + 1,
                          static_cast<Eigen::Index>(views.size()) + 1);
    for (std::size_t a = 0; a <= views.size(); ++a)
      for (std::size_t b = 0; b <= views.size(); ++b)
        problem.travel(a, b) =
            travelTime(a == 0 ? at : views[a - 1], b == 0 ? at : views[b - 1], robot_);

    const CoveringTour tour = planCoveringTour(problem);
    for (std::size_t i = 0; i < open.size(); ++i)
      if (!(tour.covered >> i & 1u)) open[i]->given_up = true;  // no view sees it
    for (const PlannedLook& l : tour.looks) {
      Planned p{views[l.view], {}, {}};
      if (l.view == standing) p.goal.reset();  // no move at all
      for (std::size_t g = 0; g < group_types.size(); ++g)
        if (l.groups >> g & 1u) p.types.push_back(group_types[g]);
      std::sort(p.types.begin(), p.types.end());
      for (std::size_t i = 0; i < open.size(); ++i)
        if (l.items >> i & 1u) p.objects.push_back(open[i]->object);
      plan_.push_back(std::move(p));
    }
    std::ostringstream note;
    note << (tour.exact ? "exact" : "greedy") << " plan: " << tour.looks.size() << " looks for "
         << __builtin_popcount(tour.covered) << " of " << open.size() << " objects, "
         << views.size() << " candidate views, estimated " << tour.cost << " s";
    return note.str();
  }
};

}  // namespace

std::unique_ptr<Strategy> makeOracle(const StrategyInputs& in, const GroundTruth* truth) {
  if (truth == nullptr) throw std::invalid_argument("the oracle needs the ground truth");
  return std::make_unique<Oracle>(in, *truth);
}

}  // namespace asr
