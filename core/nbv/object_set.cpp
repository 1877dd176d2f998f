#include "core/nbv/object_set.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace asr::nbv {

double rewardOf(const std::vector<TypeScore>& scores, std::uint64_t mask, double weighted_movement,
                double total_runtime_s, double u_max, const NbvParameters& p, double* utility_out,
                double* recognition_out, double* utility_sum_out) {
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
    utility = p.aggregation == Aggregation::SumTimesInverseCost ? u / u_max
              : count > 0                                       ? u / count
                                                                : 0.0;
    reward = utility * (weighted_movement + p.omega_recognition * io) / inverseCostNormalization(p);
  }
  if (utility_out) *utility_out = utility;
  if (recognition_out) *recognition_out = io;
  if (utility_sum_out) *utility_sum_out = u;
  return reward;
}

namespace {

ObjectSetChoice finish(const std::vector<TypeScore>& scores, std::uint64_t mask,
                       double weighted_movement, double total_runtime_s, double u_max,
                       const NbvParameters& p) {
  ObjectSetChoice c;
  c.reward = rewardOf(scores, mask, weighted_movement, total_runtime_s, u_max, p, &c.utility,
                      &c.recognition, &c.utility_sum);
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (mask >> i & 1u) c.types.push_back(scores[i].type);
  return c;
}

// SumTimesInverseCost: maximises (sum U_t) (K - sum c_t) with K = weighted movement + w_Rec and
// c_t = w_Rec t(o) / sum t(o), which is r up to the positive factor 1 / (U_max W). Depth-first,
// taking a type before leaving it out; the types by falling U_t. Leaves are compared by rewardOf,
// so the set and reward are those of the power set.
class SumProductSearch {
 public:
  SumProductSearch(const std::vector<TypeScore>& s, double weighted_movement,
                   double total_runtime_s, double u_max, const NbvParameters& p)
      : s_(s), wm_(weighted_movement), total_(total_runtime_s), u_max_(u_max), p_(p), n_(s.size()) {
    for (std::size_t i = 0; i < n_; ++i) order_[i] = static_cast<int>(i);
    std::sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(n_), [&](int a, int b) {
      return s[a].utility_sum > s[b].utility_sum || (s[a].utility_sum == s[b].utility_sum && a < b);
    });
    rest_[n_] = 0;
    for (std::size_t k = n_; k-- > 0;) rest_[k] = rest_[k + 1] + s[order_[k]].utility_sum;
    k_ = weighted_movement + p.omega_recognition;
    c_per_s_ = total_runtime_s > 0 ? p.omega_recognition / total_runtime_s : 0.0;
  }

  std::uint64_t run() {
    visit(0, 0, 0.0, 0.0);
    return best_mask_;
  }

 private:
  void visit(std::size_t k, std::uint64_t mask, double u, double runtime) {
    const double second = k_ - c_per_s_ * runtime;
    // Adding types only lowers the second factor. A branch that can at best tie is cut too (to
    // 1e-12 relative, the products' rounding), so equal utilities cost no search; only sets
    // within 1e-12 of the best may then differ from the power set's choice.
    if (best_mask_ != 0 && (u + rest_[k]) * second <= best_product_ * (1 + 1e-12)) return;
    if (k == n_) {
      if (mask == 0) return;
      const double r = rewardOf(s_, mask, wm_, total_, u_max_, p_, nullptr, nullptr);
      if (best_mask_ == 0 || r > best_reward_ || (r == best_reward_ && mask < best_mask_)) {
        best_mask_ = mask;
        best_reward_ = r;
        best_product_ = u * second;
      }
      return;
    }
    const TypeScore& t = s_[order_[k]];
    visit(k + 1, mask | std::uint64_t{1} << order_[k], u + t.utility_sum, runtime + t.runtime_s);
    visit(k + 1, mask, u, runtime);
  }

  const std::vector<TypeScore>& s_;
  double wm_, total_, u_max_;
  const NbvParameters& p_;
  std::size_t n_;
  std::array<int, 64> order_{};
  std::array<double, 65> rest_{};
  double k_ = 0, c_per_s_ = 0;
  std::uint64_t best_mask_ = 0;
  double best_reward_ = 0, best_product_ = 0;
};

std::uint64_t perTypeMask(const std::vector<TypeScore>& s, double weighted_movement,
                          double total_runtime_s, const NbvParameters& p, double u_max) {
  if (p.aggregation == Aggregation::SumTimesInverseCost)
    return SumProductSearch(s, weighted_movement, total_runtime_s, u_max, p).run();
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
