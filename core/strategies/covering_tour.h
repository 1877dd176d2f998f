#pragma once
// The cheapest tour of views that detects every item (docs/strategies.md, "The oracle"): set
// cover over candidate views and the tour through them solved together. A look at view j costs
// the travel to it, the detector's fixed start-up time and the time of every detector (group)
// run there; it detects the items of those groups that view j sees and that no earlier look
// detected.
//
// Exact by dynamic programming over (items detected, last view) while the state space is small
// (2^items x views^2 within `exact_budget` steps, 2^items x views within 2 million states): the
// cheapest plan among all sequences of looks under this cost model, checked against brute force in
// tests/core/strategies. Beyond that, a greedy plan: repeatedly the look with the least cost per
// new item from where the robot is; a heuristic without a guaranteed bound, and labelled as such
// (CoveringTour::exact).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace asr {

inline constexpr int kMaxCoverItems = 30;

struct CoverProblem {
  int items = 0;                      // items 0..items-1, at most kMaxCoverItems
  std::vector<std::uint32_t> covers;  // per view: the items it sees (bit i: item i)
  Eigen::MatrixXd travel;             // (views + 1)^2: time from a to b; index 0 the start
  std::vector<int> item_group;        // per item: its detector, an index into group_cost
  std::vector<double> group_cost;     // per detector: its time at one look
  double look_cost = 0;               // fixed time of one detection request
};

struct PlannedLook {
  int view = 0;              // an index into CoverProblem::covers
  std::uint32_t groups = 0;  // the detectors run there (bit g: group g)
  std::uint32_t items = 0;   // the items first detected there
};

struct CoveringTour {
  std::vector<PlannedLook> looks;  // in visiting order
  double cost = 0;                 // of the whole plan, by the problem's cost model
  std::uint32_t covered = 0;       // the items some view sees: what the plan detects
  bool exact = false;              // the cheapest plan (dynamic programming), else greedy
};

// Throws std::invalid_argument for an inconsistent problem (sizes, too many items or groups).
CoveringTour planCoveringTour(const CoverProblem& problem, double exact_budget = 4e7);

// The cost of `looks` by the problem's cost model (for tests and reports).
double planCost(const CoverProblem& problem, const std::vector<PlannedLook>& looks);

}  // namespace asr
