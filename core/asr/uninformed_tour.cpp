#include "core/asr/uninformed_tour.h"

#include <algorithm>
#include <iterator>

namespace asr {
namespace {

// A base position and heading with the views it turns through and the targets they cover.
struct Candidate {
  Eigen::Vector2d position;
  double heading = 0;
  std::vector<PanTilt> views;
  std::vector<int> targets;  // ascending
};

// The candidate views grouped by (position, heading), which candidateViews lists together.
std::vector<Candidate> candidatesOf(const CandidateViews& all) {
  std::vector<Candidate> out;
  for (const CandidateView& v : all.views) {
    if (out.empty() || out.back().position != v.position_W || out.back().heading != v.heading)
      out.push_back({v.position_W, v.heading, {}, {}});
    Candidate& c = out.back();
    c.views.push_back(v.view);
    std::vector<int> merged;
    std::set_union(c.targets.begin(), c.targets.end(), v.targets.begin(), v.targets.end(),
                   std::back_inserter(merged));
    c.targets = std::move(merged);
  }
  return out;
}

// Greedy set cover over the candidates while one adds at least `min_gain` targets; returns the
// chosen ones in choice order and the targets they cover.
std::vector<TourStop> chooseStops(const std::vector<Candidate>& candidates, int target_count,
                                  int min_gain, std::vector<bool>& covered) {
  covered.assign(static_cast<std::size_t>(target_count), false);
  std::vector<TourStop> stops;
  for (;;) {
    int best = -1, best_gain = min_gain - 1;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      int gain = 0;
      for (int t : candidates[i].targets) gain += covered[t] ? 0 : 1;
      if (gain > best_gain) best_gain = gain, best = static_cast<int>(i);
    }
    if (best < 0) return stops;
    const Candidate& c = candidates[best];
    for (int t : c.targets) covered[t] = true;
    stops.push_back({c.position.x(), c.position.y(), c.heading, c.views, best_gain});
  }
}

std::vector<TourStop> nearestNeighbourOrder(std::vector<TourStop> stops, Eigen::Vector2d from) {
  std::vector<TourStop> out;
  while (!stops.empty()) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < stops.size(); ++i)
      if ((Eigen::Vector2d(stops[i].x, stops[i].y) - from).norm() <
          (Eigen::Vector2d(stops[best].x, stops[best].y) - from).norm())
        best = i;
    from = {stops[best].x, stops[best].y};
    out.push_back(stops[best]);
    stops.erase(stops.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return out;
}

}  // namespace

UninformedTour planUninformedTour(const KnownWorld& world, const OccupancyGrid& floor,
                                  const Eigen::Vector2d& start_W,
                                  const UninformedSearchParams& params) {
  const SurfaceTargets targets = surfaceTargets(world.world, params);
  const CandidateViews views = candidateViews(world, floor, start_W, targets, params);
  UninformedTour tour;
  tour.sphere_views = views.sphere_views;
  tour.surface_samples = static_cast<int>(targets.samples_W.size());
  tour.candidates = views.positions;
  std::vector<bool> covered;
  tour.stops = nearestNeighbourOrder(
      chooseStops(candidatesOf(views), targets.count(), params.min_new_targets, covered), start_W);
  for (int i = 0; i < tour.surface_samples; ++i) {
    const int sides = static_cast<int>(covered[4 * i]) + covered[4 * i + 1] + covered[4 * i + 2] +
                      covered[4 * i + 3];
    tour.covered_samples += sides > 0;
    tour.covered_targets += sides;
  }
  return tour;
}

}  // namespace asr
