#pragma once
// Whether a straight segment passes through an oriented box: the line-of-sight test of the
// uninformed search's tour planner (furniture and walls hide what lies behind them).

#include <Eigen/Core>

#include "core/geometry/oriented_box.h"

namespace asr {

// True when some point of the segment from a_W to b_W lies inside the box or on its surface
// (slab test in the box frame).
bool segmentIntersectsBox(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                          const OrientedBox& box);

}  // namespace asr
