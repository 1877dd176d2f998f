#pragma once
// Generated demonstrations (docs/scenario-format.md, "slide_square"): trajectories that a scene
// file describes by a rule instead of listing every pose, for the learning of scene models
// (paper Sec. IV, demonstrations as 6-DoF trajectories of the objects).

#include <vector>

#include "core/geometry/pose.h"

namespace asr::sim {

struct SlideSquare {
  Pose3 X_WO_centre = Pose3::Identity();  // the object at the square's centre
  double side = 0.1;                      // edge of the square, m (> 0)
  int samples = 16;                       // time steps (> 0)
  std::vector<double> heights;            // optional world z per block of samples (<= samples)
  int phase = 0;                          // start index in the serpentine, in [0, samples)
};

// The object slid over a square of edge `side` in the world xy plane around the centre, its
// orientation unchanged: the first `samples` points of a k x k grid (k = ceil(sqrt(samples)),
// spacing side / (k - 1); a single point at the centre when k = 1) visited row by row in
// serpentine order (rows along +x, alternating direction; rows stepping along +y). With
// `heights`, sample i gets z = heights[i * heights.size() / samples]: the samples are split into
// consecutive equal blocks, one per height. With `phase` p, sample i takes the position of
// serpentine point (i + p) mod samples (its height still follows i): objects of one scene slid
// with different phases move independently, so their relative poses vary as in a real
// demonstration. Throws std::invalid_argument for side <= 0, samples <= 0, more heights than
// samples or a phase outside [0, samples).
std::vector<Pose3> slideSquare(const SlideSquare& rule);

}  // namespace asr::sim
