#pragma once
// Where a scene may stand before any look (docs/asr-loop.md, "Presence and absence"): a prior
// over the support surfaces' sample points, for the presence belief (core/asr/presence_belief.h)
// and the direct search's first views. Objects stand where they were demonstrated, mostly:
//
//   pi(k) = (1 - w) / K + w D(k),
//
// K samples, w the demonstration weight, D the demonstrated positions' share of sample k: each
// demonstrated position (every object at every time step) weighs the same and is shared equally
// by the samples within `radius` of it; positions no sample is near are left out, and when none
// is near any sample, pi is uniform.

#include <vector>

#include <Eigen/Core>

namespace asr {

// pi over `samples_W` (summing to 1; empty without samples). Throws std::invalid_argument for a
// radius that is not positive or a weight outside [0, 1].
std::vector<double> scenePlacePrior(const std::vector<Eigen::Vector3d>& samples_W,
                                    const std::vector<Eigen::Vector3d>& demonstrated_W,
                                    double radius, double demonstration_weight);

}  // namespace asr
