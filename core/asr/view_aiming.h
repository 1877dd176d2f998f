#pragma once
// Aiming a next-best view at what it was chosen for. Algorithm 1 picks orientations from a
// spiral of about 10 deg spacing (384 samples), while the simulated detector, like the original's,
// needs all eight corners of an object's box inside both frustums (20 deg high): a tall object
// predicted at the edge of the chosen view is then not detected. The NBV is therefore turned,
// from the same position, towards the centroid of the poses of its object set inside its
// frustum, and the turned view is kept when it rates at least as well (docs/asr-loop.md). The
// original re-aimed too, at the point 0.95 m ahead of the NBV (PTU_POSE_CORRECTION;
// docs/original-system.md, PTU pose correction and State thresholds).

#include <optional>

#include "core/nbv/nbv_estimator.h"

namespace asr {

// The aimed view (rated with rateView and the last iteration step's U_max), or nothing when no
// pose of the set is in the view, the tilt would leave the PTU range, or the aimed view's
// utility (the mean for MeanTimesInverseCost, else the unnormalised sum) is lower than
// `result.best`'s.
std::optional<nbv::RatedView> aimAtPredictions(const nbv::NbvProblem& problem,
                                               const nbv::NbvResult& result);

}  // namespace asr
