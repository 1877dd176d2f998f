#include "core/nbv/object_set.h"

#include <stdexcept>
#include <string>

namespace asr::nbv {

double rewardOf(const std::vector<TypeScore>& scores, std::uint64_t mask, double weighted_movement,
                double total_runtime_s, double u_max, const NbvParameters& p, double* utility_out,
                double* recognition_out) {
  double u = 0, runtime = 0;
  int count = 0;
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (mask >> i & 1u) {
      u += scores[i].utility_sum;
      count += scores[i].pose_count;
      runtime += scores[i].runtime_s;
    }
  const double io = recognitionInverseCost(runtime, total_runtime_s);
  double reward = 0, utility = 0;
  if (p.aggregation == Aggregation::WeightedSum) {
    utility = u;
    reward = (p.omega_utility * u / u_max + weighted_movement + p.omega_recognition * io) /
             ratingNormalization(p);
  } else {
    utility = count > 0 ? u / count : 0.0;
    reward = utility * (weighted_movement + p.omega_recognition * io) / inverseCostNormalization(p);
  }
  if (utility_out) *utility_out = utility;
  if (recognition_out) *recognition_out = io;
  return reward;
}

namespace {

ObjectSetChoice finish(const std::vector<TypeScore>& scores, std::uint64_t mask,
                       double weighted_movement, double total_runtime_s, double u_max,
                       const NbvParameters& p) {
  ObjectSetChoice c;
  c.reward = rewardOf(scores, mask, weighted_movement, total_runtime_s, u_max, p, &c.utility,
                      &c.recognition);
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (mask >> i & 1u) c.types.push_back(scores[i].type);
  return c;
}

std::uint64_t perTypeMask(const std::vector<TypeScore>& s, double weighted_movement,
                          double total_runtime_s, const NbvParameters& p, double u_max) {
  if (p.aggregation == Aggregation::WeightedSum) {
    std::uint64_t mask = 0;
    std::size_t best = 0;
    double best_gain = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double gain = p.omega_utility * s[i].utility_sum / u_max -
                          p.omega_recognition * s[i].runtime_s / total_runtime_s;
      if (gain > 0) mask |= std::uint64_t{1} << i;
      if (i == 0 || gain > best_gain) {
        best = i;
        best_gain = gain;
      }
    }
    return mask ? mask : std::uint64_t{1} << best;
  }
  std::size_t best = 0;
  double best_reward = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = rewardOf(s, std::uint64_t{1} << i, weighted_movement, total_runtime_s, u_max,
                              p, nullptr, nullptr);
    if (i == 0 || r > best_reward) {
      best = i;
      best_reward = r;
    }
  }
  return std::uint64_t{1} << best;
}

}  // namespace

std::uint64_t bestObjectSet(const std::vector<TypeScore>& scores, double weighted_movement,
                            double total_runtime_s, double u_max, const NbvParameters& p,
                            double& reward) {
  reward = 0;
  if (scores.empty()) return 0;
  if (scores.size() > 63) throw std::invalid_argument("more than 63 object types in one view");
  std::uint64_t best_mask = 1;
  if (p.object_set_search == ObjectSetSearch::PerType) {
    best_mask = perTypeMask(scores, weighted_movement, total_runtime_s, p, u_max);
  } else {
    if (scores.size() > 24)
      throw std::invalid_argument("power-set search over " + std::to_string(scores.size()) +
                                  " object types (at most 24)");
    double best = 0;
    const std::uint64_t end = std::uint64_t{1} << scores.size();
    for (std::uint64_t mask = 1; mask < end; ++mask) {
      const double r =
          rewardOf(scores, mask, weighted_movement, total_runtime_s, u_max, p, nullptr, nullptr);
      if (mask == 1 || r > best) {
        best = r;
        best_mask = mask;
      }
    }
  }
  reward =
      rewardOf(scores, best_mask, weighted_movement, total_runtime_s, u_max, p, nullptr, nullptr);
  return best_mask;
}

ObjectSetChoice chooseObjectSet(const std::vector<TypeScore>& scores, double weighted_movement,
                                double total_runtime_s, double u_max, const NbvParameters& p) {
  double reward = 0;
  const std::uint64_t mask =
      bestObjectSet(scores, weighted_movement, total_runtime_s, u_max, p, reward);
  if (mask == 0) return {};
  return finish(scores, mask, weighted_movement, total_runtime_s, u_max, p);
}

}  // namespace asr::nbv
