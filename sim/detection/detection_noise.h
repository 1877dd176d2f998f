#pragma once
// The errors of the simulated detector (docs/simulator.md, "Detection"), all drawn from the
// generator passed in with core/common/random.h, so a seed fixes them on every platform:
//  - pose noise: a Gaussian offset of the position (per world axis) and a rotation by a
//    Gaussian rotation vector (per object axis) applied in the object frame;
//  - a false positive (paper Fig. 7, 4: a "false detection ... discarded as not in frustum"):
//    a pose near the current view, uniform in a box slightly larger than the frustum, so some
//    land outside it, with a uniform yaw.

#include <random>

#include "core/geometry/frustum.h"
#include "core/geometry/pose.h"

namespace asr::sim {

Pose3 perturbPose(const Pose3& X_WO, double position_sigma_m, double orientation_sigma_rad,
                  std::mt19937_64& rng);

// A wrong pose near the pivot X_WP's view: depth uniform in [ncp / 2, 1.2 fcp], lateral and
// vertical offsets uniform within 1.2 times the frustum's half-widths at that depth.
Pose3 falsePositivePose(const Pose3& X_WP, const FrustumParams& frustum, std::mt19937_64& rng);

}  // namespace asr::sim
