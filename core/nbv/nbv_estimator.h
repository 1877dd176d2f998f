#pragma once
// Next-best-view estimation (paper Sec. VI-C, Algorithms 1-3): the best combination of a camera
// view and the object set to search there, from predicted poses with lines of sight, the
// current robot configuration and an occupancy grid. Deterministic: same input, same result,
// bit for bit.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/occupancy_grid.h"
#include "core/geometry/oriented_box.h"
#include "core/geometry/pose.h"
#include "core/nbv/inverse_cost.h"
#include "core/nbv/nbv_parameters.h"
#include "core/nbv/predicted_poses.h"
#include "core/nbv/view_index.h"
#include "core/robot/kinematics.h"

namespace asr::nbv {

struct NbvProblem {
  PredictedPoses poses;
  std::vector<int> target_types;  // type indices to search; empty = every type
  RobotConfiguration current;     // C_C
  OccupancyGrid map;              // raw; inflated by params.robot_radius for the search
  // `map` inflated by params.robot_radius, when the caller has built it already (the ASR loop,
  // once per run); null: the estimate inflates `map` itself. Not written to problem files.
  std::shared_ptr<const OccupancyGrid> inflated_map;
  NbvParameters params;
  // The boxes of objects already found: poses behind them add no utility (core/nbv/occlusion.h).
  std::vector<OrientedBox> occluders;
};

struct RatedView {
  Pose3 X_WP = Pose3::Identity();    // camera pivot pose (the view V)
  RobotConfiguration configuration;  // realises X_WP (core/robot/inverse_kinematics.h)
  std::vector<int> types;            // the object set {o} to search, ascending type indices
  double utility = 0;      // WeightedSum: sum of U_t; Mean: the paper's mean; Sum: sum U_t / U_max
  double utility_sum = 0;  // sum of U_t over the set, unnormalised (any aggregation)
  InverseCosts costs;      // movement terms, unweighted
  double recognition = 0;  // io of the set, unweighted
  double reward = 0;
};

struct IterationStep {
  double contractor = 1;                   // c = 1 / 2^k
  double hex_radius = 0;                   // m, this step's hexagon radius (spacing_rule)
  std::vector<Eigen::Vector2d> positions;  // positions rated (after pruning)
  std::size_t candidates_rated = 0;        // positions x orientations
  double u_max = 0;  // the step's utility normaliser (WeightedSum, SumTimesInverseCost)
  bool found = false;
  RatedView best;
  // The best view whose object set differs from best's (step 0 of refine_other_set).
  bool other_found = false;
  RatedView other;
};

struct NbvResult {
  bool found = false;  // false when no candidate has any utility
  RatedView best;
  std::size_t candidates_rated = 0;  // over both searches with refine_other_set
  std::vector<IterationStep> steps;  // the returned search's steps
};

// Algorithm 1: hexagon grids of contractor c = 1, 1/2, 1/4, ... centred on the best view so
// far and shrinking by params.spacing_rule, until params.stop_rule holds, the Doubling rule's
// min_spacing step ran, or max_iterations steps ran. Throws std::invalid_argument
// for invalid parameters or target types. Builds the ViewIndex of problem.params first.
NbvResult estimateNbv(const NbvProblem& problem);
// The same with a ViewIndex built beforehand (the same result bit for bit): what a caller that
// estimates again and again with one sensor set-up does, like the ASR loop. Throws
// std::invalid_argument unless index.compatibleWith(problem.params).
NbvResult estimateNbv(const NbvProblem& problem, const ViewIndex& index);

// The exhaustive reference: the same rating over a hexagon lattice of radius `hex_radius`
// (anchored at the current pivot) covering the whole occupancy grid, in one step.
NbvResult exhaustiveNbv(const NbvProblem& problem, double hex_radius);
// The same with a ViewIndex built beforehand (see estimateNbv).
NbvResult exhaustiveNbv(const NbvProblem& problem, double hex_radius, const ViewIndex& index);

// The rating of one view by the plain per-pose formulas (no prefilters), normalised
// (WeightedSum, SumTimesInverseCost) by the larger of `u_max` and the view's own U(V, all
// types), so that the view counts among the candidates U_max is taken over. The view must be
// realisable (reachablePivotPose); throws std::invalid_argument otherwise.
RatedView rateView(const NbvProblem& problem, const Pose3& X_WP, double u_max);

}  // namespace asr::nbv
