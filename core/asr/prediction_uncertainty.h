#pragma once
// Predictions that carry the orientation error of the objects they were predicted from (paper
// Sec. VII-C: "ASR compensates position errors proportional to the frustum size, but is
// susceptible to orientation errors, depending on the length of the encountered relations").
// An instance recognised from objects turned by delta about the vertical, against the
// demonstrations, predicts a missing object at distance L from them about L * delta off. The
// cloud models that (docs/asr-loop.md, "Predictions that carry their uncertainty"): every
// predicted pose is turned about the vertical through the centroid of the instance's found
// objects by its own angle drawn from N(0, sigma^2), so the cloud spreads along an arc that
// grows with the relation's length; sigma = 0 leaves the prediction as the paper's.

#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/asr/prediction.h"
#include "core/common/random.h"

namespace asr {

// Turns every pose of `predictions` about the vertical through pivot_W by an angle drawn from
// N(0, sigma^2) (rad; one standardNormal of core/common/random.h per pose, in order). Throws
// std::invalid_argument for a negative or non-finite sigma; sigma = 0 changes nothing and draws
// nothing.
void widenPredictions(std::vector<Prediction>& predictions, const Eigen::Vector3d& pivot_W,
                      double sigma, std::mt19937_64& rng);

}  // namespace asr
