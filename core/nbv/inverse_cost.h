#pragma once
// The inverse costs of moving from the current configuration to a view's configuration (paper
// Algo. 3, in the exact shape of the original system, docs/original-system.md, NBV inverse costs).
// Every term is in [0, 1], 1 meaning free.

#include "core/nbv/nbv_parameters.h"
#include "core/robot/kinematics.h"

namespace asr::nbv {

struct InverseCosts {
  double base_distance = 1;  // exp(-d^2 / (2 sigma^2)), d the xy distance of the base
  double base_rotation = 1;  // 1 - (turn to the driving direction + turn to the goal) / (2 pi)
  double pan = 1;            // 1 - |d pan| / (pan_max - pan_min)
  double tilt = 1;           // 1 - |d tilt| / (tilt_max - tilt_min)
  bool ptu_uses_pan = true;  // which PTU axis the ptu term stands for (the slower one)
  double ptu = 1;            // pan or tilt, whichever has the smaller weighted inverse cost
  // w_B c_b + w_PTU c_ptu + w_R c_r: the part of C(V, T) that does not depend on the object set.
  double weighted_movement = 0;
};

InverseCosts movementInverseCosts(const RobotConfiguration& from, const RobotConfiguration& to,
                                  const NbvParameters& params);

// io = 1 - sum over the chosen types of t(o) / sum over all target types of t(o).
inline double recognitionInverseCost(double chosen_runtime_s, double total_runtime_s) {
  return total_runtime_s > 0 ? 1.0 - chosen_runtime_s / total_runtime_s : 0.0;
}

}  // namespace asr::nbv
