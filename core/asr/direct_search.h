#pragma once
// ASR's direct search: where the indirect search runs dry (no scene instance left whose
// predictions could be searched) while objects are still missing, the robot looks at the
// support surfaces no view of the run has covered yet, as the original system switched to its
// direct search manager, and goes back to indirect search as soon as a view finds an object
// (docs/asr-loop.md, "Direct search").
//
// It plans on the uninformed tour's targets and candidate views (core/asr/surface_coverage.h),
// from the map alone. Every view at which the run detected marks the targets it saw as covered.
// The next view is the candidate that covers at least `min_new_targets` targets not covered yet
// and has the highest rate of weighted new targets per second (travel plus detection): a target
// weighs 1, plus 1 for every missing object whose predictions (from any cloud of the run) came
// within `promising_radius` of its sample, so the search looks around where failed predictions
// were first, nearest first.

#include <optional>
#include <vector>

#include "core/asr/surface_coverage.h"
#include "core/asr/uninformed_search_params.h"
#include "core/episode/identity_catalogue.h"
#include "core/world/known_world.h"

namespace asr {

struct DirectView {
  int index = -1;            // into the candidate views
  RobotConfiguration goal;   // base pose and PTU angles
  int new_targets = 0;       // targets not covered before
  double weighted_gain = 0;  // their weights' sum
  double cost_s = 0;         // travel and detection time the rate divides by, s
};

class DirectSearch {
 public:
  // `targets` of the known world (surfaceTargets); candidate views are planned at the first
  // next(). Throws std::invalid_argument for invalid parameters or a non-positive radius.
  DirectSearch(const KnownWorld& world, SurfaceTargets targets, UninformedSearchParams params,
               double promising_radius);

  // A detection ran and saw these targets (targetsSeenBy): they are covered. Returns how many
  // were new.
  int markSeen(const std::vector<int>& seen);
  // Predictions of `object` at these positions (m): samples within the radius become promising
  // for it.
  void addPredictions(ObjectId object, const std::vector<Eigen::Vector3d>& positions_W);

  // The next view from configuration `from` on `floor`, `missing` being the objects still
  // missing and `detection_s` the time a detection there takes. `sample_bonus` (per sample, or
  // empty) is added once per sample a view holds, covered or not: what looking there again is
  // still worth (the presence belief's unexplained mass). Views that add min_new_targets
  // uncovered targets or whose bonus reaches kMinBonus come first; when none is left, the best
  // view that adds at least one (so that every surface, however small, is searched); nothing
  // when no view adds any.
  std::optional<DirectView> next(const OccupancyGrid& floor, const RobotConfiguration& from,
                                 const std::vector<ObjectId>& missing, double detection_s,
                                 const std::vector<double>& sample_bonus = {});
  static constexpr double kMinBonus = 0.5;  // half an uncovered target's weight
  // A detection ran at view `index`: its own targets count as covered as well, whatever the
  // reached cameras saw, so that the search always moves on.
  void markSearched(int index);
  // The robot could not reach view `index`: no view at its base position is chosen again.
  void retireUnreachable(int index);

  int targetCount() const { return targets_.count(); }
  int coveredTargets() const;
  // Samples some missing object's predictions came near (for pictures).
  std::vector<Eigen::Vector3d> promisingSamples(const std::vector<ObjectId>& missing) const;
  // Samples no view has covered from any side (for pictures).
  std::vector<Eigen::Vector3d> uncoveredSamples() const;
  const SurfaceTargets& targets() const { return targets_; }

 private:
  double weightOf(int target, const std::vector<ObjectId>& missing) const;

  KnownWorld world_;  // the scenario it views outlives the search
  UninformedSearchParams params_;
  double promising_radius_;
  SurfaceTargets targets_;
  std::vector<bool> covered_;                     // per target
  std::vector<std::vector<ObjectId>> promising_;  // per sample: objects predicted near it
  std::optional<CandidateViews> views_;
  std::vector<bool> retired_;  // per candidate view
};

}  // namespace asr
