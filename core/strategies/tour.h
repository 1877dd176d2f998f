#pragma once
// A short open tour through stops (docs/strategies.md, "Tours"): nearest neighbour from the
// start, then 2-opt, as the original's direct search manager orders its poses
// (asr_direct_search_manager). The tour starts at the robot and ends at its last stop.

#include <vector>

#include <Eigen/Core>

namespace asr {

// cost(i, j): the cost of going from i to j, symmetric; index 0 is the start, 1..n the stops.
// Returns the stops 1..n in visiting order: nearest neighbour (ties: the lower index), then
// segment reversals while one shortens the tour (at most `max_passes` passes over all pairs).
std::vector<int> shortTour(const Eigen::MatrixXd& cost, int max_passes = 100);

// The cost of visiting `order` (stops of `cost`) from the start 0.
double tourCost(const Eigen::MatrixXd& cost, const std::vector<int>& order);

}  // namespace asr
