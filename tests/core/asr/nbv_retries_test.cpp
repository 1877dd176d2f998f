// NBV_CALCULATION's retries at finer start spacings (core/asr/nbv_retries.h; ours, the paper
// runs Algorithm 1 once): a map whose only free patch lies between the points of the 0.5 m grid.
#include <gtest/gtest.h>

#include <limits>

#include "core/asr/nbv_retries.h"
#include "core/nbv/candidate_sampling.h"
#include "core/nbv/random_problem.h"
#include "core/robot/kinematics.h"

namespace asr {
namespace {

// The smallest distance from `p` to a position of the grid of radius r that step 0 lays over
// the map, aligned to the current pivot.
double distanceToGrid(const nbv::NbvProblem& pb, double r, const Eigen::Vector2d& p) {
  std::vector<Eigen::Vector2d> grid;
  nbv::hexGridInBox(cameraPoses(pb.params.mount, pb.current).X_WP.translation().head<2>(), r,
                    pb.map.origin(), pb.map.origin() + pb.map.size(), grid);
  double d = std::numeric_limits<double>::infinity();
  for (const auto& g : grid) d = std::min(d, (g - p).norm());
  return d;
}

TEST(NbvRetries, FindsTheViewBetweenTheCoarseGridsPointsOnlyWithARetry) {
  nbv::RandomProblemSpec spec;
  spec.poses = 400;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    nbv::NbvProblem pb = nbv::randomProblem(spec, seed);
    pb.params.robot_radius = 0.05;
    nbv::NbvProblem fine = pb;
    fine.params.start_spacing = 0.25;
    const nbv::NbvResult at_fine = nbv::estimateNbv(fine);
    if (!at_fine.found) continue;
    // Step 0's best of the 0.25 m grid, at least 0.2 m from every point of the 0.5 m grid.
    const Eigen::Vector2d v = at_fine.steps[0].best.X_WP.translation().head<2>();
    if (distanceToGrid(pb, 0.5, v) < 0.2) continue;
    // Everything blocked but a 0.24 m square around it (0.14 m once inflated by 5 cm).
    pb.map.fillBox(pb.map.origin(), pb.map.origin() + pb.map.size(), CellState::Occupied);
    pb.map.fillBox(v - Eigen::Vector2d(0.12, 0.12), v + Eigen::Vector2d(0.12, 0.12),
                   CellState::Free);
    const nbv::ViewIndex index(pb.params);
    int retried = -1;
    nbv::NbvProblem once = pb;
    EXPECT_FALSE(estimateWithRetries(once, index, 0, retried).found) << "seed " << seed;
    EXPECT_EQ(retried, 0);
    nbv::NbvProblem twice = pb;
    const nbv::NbvResult found = estimateWithRetries(twice, index, 2, retried);
    ASSERT_TRUE(found.found) << "seed " << seed;
    EXPECT_EQ(retried, 1);
    EXPECT_DOUBLE_EQ(twice.params.start_spacing, 0.25);
    EXPECT_LT((found.steps[0].best.X_WP.translation().head<2>() - v).norm(), 0.15);
    return;
  }
  FAIL() << "no seed whose best lies between the coarse grid's points";
}

}  // namespace
}  // namespace asr
