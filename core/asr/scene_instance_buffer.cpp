#include "core/asr/scene_instance_buffer.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "core/common/random.h"

namespace asr {
namespace {

constexpr double kTie = 1e-9;

}  // namespace

void SceneInstanceBuffer::replace(std::vector<ism::SceneInstance> instances) {
  instances_ = std::move(instances);
  std::stable_sort(instances_.begin(), instances_.end(),
                   [](const auto& a, const auto& b) { return a.confidence > b.confidence; });
}

ism::SceneInstance SceneInstanceBuffer::takeBest(std::mt19937_64& rng) {
  if (instances_.empty()) throw std::logic_error("takeBest on an empty instance buffer");
  std::size_t ties = 1;
  while (ties < instances_.size() &&
         instances_[ties].confidence >= instances_.front().confidence - kTie)
    ++ties;
  std::size_t pick = 0;
  if (ties > 1) pick = uniformIndex(rng, ties);  // one draw, only on a tie
  ism::SceneInstance best = std::move(instances_[pick]);
  instances_.erase(instances_.begin() + static_cast<std::ptrdiff_t>(pick));
  return best;
}

std::vector<SceneInstanceBuffer::Drawn> SceneInstanceBuffer::takeResampled(int draws,
                                                                           std::mt19937_64& rng) {
  if (instances_.empty()) throw std::logic_error("takeResampled on an empty instance buffer");
  if (draws < 1) throw std::invalid_argument("importance resampling needs at least one draw");
  // equal_results_number: the m best of every scene present, m = the smallest scene count.
  std::map<int, int> per_scene;
  for (const auto& i : instances_) ++per_scene[i.scene];
  int m = static_cast<int>(instances_.size());
  for (const auto& [scene, count] : per_scene) m = std::min(m, count);
  std::vector<std::size_t> candidates;  // indices into instances_, by descending confidence
  std::map<int, int> taken;
  for (std::size_t i = 0; i < instances_.size(); ++i)
    if (taken[instances_[i].scene]++ < m) candidates.push_back(i);

  std::vector<double> weights;
  double sum = 0;
  for (std::size_t i : candidates) sum += instances_[i].confidence;
  for (std::size_t i : candidates) weights.push_back(sum > 0 ? instances_[i].confidence : 1.0);
  std::vector<int> times(candidates.size(), 0);
  for (int d = 0; d < draws; ++d) ++times[discreteIndex(rng, weights)];  // one output each

  std::vector<Drawn> drawn;
  std::vector<bool> remove(instances_.size(), false);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (times[k] == 0) continue;
    drawn.push_back({instances_[candidates[k]], times[k]});
    remove[candidates[k]] = true;
  }
  std::vector<ism::SceneInstance> rest;
  for (std::size_t i = 0; i < instances_.size(); ++i)
    if (!remove[i]) rest.push_back(std::move(instances_[i]));
  instances_ = std::move(rest);
  return drawn;
}

}  // namespace asr
