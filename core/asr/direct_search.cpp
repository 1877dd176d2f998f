#include "core/asr/direct_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/geometry/angles.h"

namespace asr {

DirectSearch::DirectSearch(const KnownWorld& world, SurfaceTargets targets,
                           UninformedSearchParams params, double promising_radius)
    : world_(world),
      params_(std::move(params)),
      promising_radius_(promising_radius),
      targets_(std::move(targets)),
      covered_(static_cast<std::size_t>(targets_.count()), false),
      promising_(targets_.samples_W.size()) {
  if (!(promising_radius > 0) || !std::isfinite(promising_radius))
    throw std::invalid_argument("direct search: promising radius must be > 0");
}

int DirectSearch::markSeen(const std::vector<int>& seen) {
  int added = 0;
  for (const int t : seen) {
    added += covered_[t] ? 0 : 1;
    covered_[t] = true;
  }
  return added;
}

void DirectSearch::addPredictions(ObjectId object,
                                  const std::vector<Eigen::Vector3d>& positions_W) {
  const double r2 = promising_radius_ * promising_radius_;
  for (std::size_t s = 0; s < targets_.samples_W.size(); ++s) {
    std::vector<ObjectId>& near = promising_[s];
    if (std::find(near.begin(), near.end(), object) != near.end()) continue;
    const bool close = std::any_of(positions_W.begin(), positions_W.end(), [&](const auto& p) {
      return (p - targets_.samples_W[s]).squaredNorm() <= r2;
    });
    if (close) near.push_back(object);
  }
}

double DirectSearch::weightOf(int target, const std::vector<ObjectId>& missing) const {
  double w = 1;
  for (const ObjectId o : promising_[target / 4])
    w += std::find(missing.begin(), missing.end(), o) != missing.end() ? 1 : 0;
  return w;
}

std::optional<DirectView> DirectSearch::next(const OccupancyGrid& floor,
                                             const RobotConfiguration& from,
                                             const std::vector<ObjectId>& missing,
                                             double detection_s,
                                             const std::vector<double>& sample_bonus) {
  if (!views_) {
    views_ = candidateViews(world_, floor, {from.x, from.y}, targets_, params_);
    retired_.assign(views_->views.size(), false);
  }
  const Robot& robot = world_.robot;
  // The best view that adds min_new_targets (or whose bonus reaches kMinBonus), and the best that
  // adds fewer but at least one: taken only when no view of the first kind is left, so that
  // small surfaces are searched once the large ones are covered.
  std::optional<DirectView> best, small;
  double best_rate = 0, small_rate = 0;
  for (std::size_t i = 0; i < views_->views.size(); ++i) {
    if (retired_[i]) continue;
    const CandidateView& v = views_->views[i];
    int fresh = 0;
    double gain = 0;
    double bonus = 0;
    int last_sample = -1;
    for (const int t : v.targets) {  // ascending: a sample's four sides are adjacent
      if (!sample_bonus.empty() && t / 4 != last_sample) {
        last_sample = t / 4;
        bonus += sample_bonus[static_cast<std::size_t>(last_sample)];
      }
      if (covered_[t]) continue;
      ++fresh;
      gain += weightOf(t, missing);
    }
    if (fresh == 0 && bonus < kMinBonus) continue;
    const bool enough = fresh >= params_.min_new_targets || bonus >= kMinBonus;
    gain += bonus;
    const double travel =
        (v.position_W - Eigen::Vector2d(from.x, from.y)).norm() / robot.max_linear_speed +
        std::abs(wrapToPi(v.heading - from.heading)) / robot.max_angular_speed;
    const double cost = travel + detection_s;
    const double rate = gain / cost;
    std::optional<DirectView>& kept = enough ? best : small;
    double& kept_rate = enough ? best_rate : small_rate;
    if (kept && rate <= kept_rate) continue;
    kept_rate = rate;
    kept = DirectView{static_cast<int>(i),
                      {v.position_W.x(), v.position_W.y(), v.heading, v.view.pan, v.view.tilt},
                      fresh,
                      gain,
                      cost};
  }
  return best ? best : small;
}

void DirectSearch::markSearched(int index) {
  if (!views_ || index < 0 || index >= static_cast<int>(views_->views.size()))
    throw std::out_of_range("direct search: no candidate view " + std::to_string(index));
  for (const int t : views_->views[index].targets) covered_[t] = true;
}

void DirectSearch::retireUnreachable(int index) {
  if (!views_ || index < 0 || index >= static_cast<int>(views_->views.size()))
    throw std::out_of_range("direct search: no candidate view " + std::to_string(index));
  const Eigen::Vector2d at = views_->views[index].position_W;
  for (std::size_t i = 0; i < views_->views.size(); ++i)
    if (views_->views[i].position_W == at) retired_[i] = true;
}

int DirectSearch::coveredTargets() const {
  return static_cast<int>(std::count(covered_.begin(), covered_.end(), true));
}

std::vector<Eigen::Vector3d> DirectSearch::uncoveredSamples() const {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t s = 0; s < targets_.samples_W.size(); ++s)
    if (!covered_[4 * s] && !covered_[4 * s + 1] && !covered_[4 * s + 2] && !covered_[4 * s + 3])
      out.push_back(targets_.samples_W[s]);
  return out;
}

std::vector<Eigen::Vector3d> DirectSearch::promisingSamples(
    const std::vector<ObjectId>& missing) const {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t s = 0; s < targets_.samples_W.size(); ++s)
    if (weightOf(4 * static_cast<int>(s), missing) > 1) out.push_back(targets_.samples_W[s]);
  return out;
}

}  // namespace asr
