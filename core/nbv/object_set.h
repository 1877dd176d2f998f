#pragma once
// The best object set {o} of one view (paper Algo. 2 lines 7-9). The movement part of the
// inverse cost is the same for every set at one view; utility and recognition cost depend on
// the set. Two searches give the same answer (docs/original-system.md, NBV object-type subsets):
// - PowerSet: every non-empty subset, as the paper does.
// - PerType: exact in O(|types|).
//   WeightedSum: the reward is a constant plus one term per type,
//   (w_U U_t / U_max - w_Rec t(o) / sum t(o)) / N, so the best set holds exactly the types
//   whose term is > 0 (or, when none is, the single best type).
//   MeanTimesInverseCost: the mean over a union never exceeds the best of its types' means
//   (mediant inequality) and the recognition term only falls with more types, so the best set
//   is the single type maximising mean_t * i({t}).
//   SumTimesInverseCost: r is proportional to (sum of U_t) (K - sum of c_t), a product of two
//   sums over the set, which no ordering decides in general (with U_t = c_t it is a partition
//   problem). A branch and bound over the types by falling U_t is exact: a branch is cut only
//   when (U so far + every remaining U_t) (K - c so far) cannot beat the best, since adding a
//   type never raises the second factor. Exponential in the worst case; BM_NbvObjects measures
//   it up to 20 types (docs/nbv.md).

#include <cstdint>
#include <vector>

#include "core/nbv/inverse_cost.h"
#include "core/nbv/nbv_parameters.h"

namespace asr::nbv {

// One type's share of a view: only types with utility_sum > 0 take part.
struct TypeScore {
  int type = 0;
  double utility_sum = 0;  // sum of ua ud un over the culled poses of the type
  int pose_count = 0;      // culled poses of the type (the paper's mean divides by it)
  double runtime_s = 0;    // t(o)
};

struct ObjectSetChoice {
  std::vector<int> types;  // ascending type indices; empty when no type takes part
  double utility = 0;      // WeightedSum: sum of U_t; Mean: sum U_t / sum n_t; Sum: sum U_t / U_max
  double utility_sum = 0;  // sum of U_t, unnormalised
  double recognition = 0;  // io of the set, unweighted
  double reward = 0;
};

// The reward of one set given the view's weighted movement inverse cost, the runtime sum of all
// target types and (WeightedSum, SumTimesInverseCost) the normaliser U_max > 0. `set` indexes
// into `scores`.
double rewardOf(const std::vector<TypeScore>& scores, std::uint64_t set_mask,
                double weighted_movement, double total_runtime_s, double u_max,
                const NbvParameters& params, double* utility_out, double* recognition_out,
                double* utility_sum_out = nullptr);

// The best set as a bit mask over `scores` (bit i = scores[i]) with its reward, allocating
// nothing: the inner loop of the search. Empty `scores` gives mask 0 and reward 0.
std::uint64_t bestObjectSet(const std::vector<TypeScore>& scores, double weighted_movement,
                            double total_runtime_s, double u_max, const NbvParameters& params,
                            double& reward);

// The best set by params.object_set_search. PowerSet throws std::invalid_argument for more than
// 24 participating types.
ObjectSetChoice chooseObjectSet(const std::vector<TypeScore>& scores, double weighted_movement,
                                double total_runtime_s, double u_max, const NbvParameters& params);

}  // namespace asr::nbv
