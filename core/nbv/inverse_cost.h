#pragma once
// The inverse costs of moving from the current configuration to a view's configuration (paper
// Algo. 3): by params.cost_terms in the exact shape of the original system
// (docs/original-system.md, NBV inverse costs) or as the paper writes them. Every term is in
// [0, 1], 1 meaning free.

#include "core/nbv/nbv_parameters.h"
#include "core/robot/kinematics.h"

namespace asr::nbv {

// Which PTU axes the ptu term stands for.
enum class PtuAxis { Pan, Tilt, Both };

struct InverseCosts {
  double base_distance = 1;  // exp(-d^2 / (2 sigma^2)), d the xy distance of the base
  // Original: 1 - (turn to the driving direction + turn to the goal) / (2 pi);
  // Paper: 1 - |heading change| / (2 pi).
  double base_rotation = 1;
  double pan = 1;   // 1 - |d pan| / (pan_max - pan_min)
  double tilt = 1;  // 1 - |d tilt| / (tilt_max - tilt_min)
  // Original: the slower axis (smaller weighted inverse cost); Paper: both.
  PtuAxis ptu_axis = PtuAxis::Pan;
  // Original: pan or tilt; Paper: (w_pan pan + w_tilt tilt) / (w_pan + w_tilt).
  double ptu = 1;
  // w_B c_b + w_PTU c_ptu + w_R c_r: the part of C(V, T) that does not depend on the object set.
  double weighted_movement = 0;
};

const char* toString(PtuAxis a);

InverseCosts movementInverseCosts(const RobotConfiguration& from, const RobotConfiguration& to,
                                  const NbvParameters& params);

// io = 1 - sum over the chosen types of t(o) / sum over all target types of t(o).
inline double recognitionInverseCost(double chosen_runtime_s, double total_runtime_s) {
  return total_runtime_s > 0 ? 1.0 - chosen_runtime_s / total_runtime_s : 0.0;
}

}  // namespace asr::nbv
