// Surface targets and what views see of them: samples on the table, seen from the side the
// camera is on, hidden by walls, and the candidate views of the tour's grid.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/asr/surface_coverage.h"
#include "core/geometry/angles.h"
#include "core/scenario/scenario_catalogue.h"
#include "tests/core/asr/fake_robot.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

CameraPoses camerasAt(const Scenario& s, const RobotConfiguration& c) {
  return cameraPoses(s.robot.mount, c);
}

// The robot at the test world's start: in front of the table's -y side, tilted down at it.
RobotConfiguration atStart(const Scenario& s) {
  return configurationOf(s.constellations.front().robot_start);
}

TEST(SurfaceCoverage, TargetsAreTheTableSamplesFromFourSides) {
  const Scenario s = tableScenario();
  const SurfaceTargets t = surfaceTargets(s.world, UninformedSearchParams{});
  // The 2.2 m x 0.8 m table top at 0.25 m: 9 x 4 samples, 5 cm above it.
  ASSERT_EQ(t.samples_W.size(), 36u);
  EXPECT_EQ(t.count(), 144);
  for (const Eigen::Vector3d& p : t.samples_W) {
    EXPECT_NEAR(p.z(), 0.80, 1e-12);
    EXPECT_LE(std::abs(p.x() - 3.0), 1.1);
    EXPECT_LE(std::abs(p.y() - 3.0), 0.4);
  }
}

TEST(SurfaceCoverage, AViewSeesSamplesFromItsSideOnly) {
  const Scenario s = tableScenario();
  const SurfaceTargets t = surfaceTargets(s.world, UninformedSearchParams{});
  const std::vector<int> seen = targetsSeenBy(t, camerasAt(s, atStart(s)), s.robot.frustum);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  for (const int target : seen) {
    EXPECT_EQ(target % 4, 3) << "the robot stands on the table's -y side";
  }
  // Turned away from the table, nothing.
  RobotConfiguration away = atStart(s);
  away.heading = degToRad(-90);
  EXPECT_TRUE(targetsSeenBy(t, camerasAt(s, away), s.robot.frustum).empty());
}

// The share of samples seen: none without a view, those of the start view's side, all of them
// from views all round, and nothing to measure in a world without support surfaces.
TEST(SurfaceCoverage, SeenSampleFractionCountsSamplesSeenFromAnySide) {
  const Scenario s = tableScenario();
  const SurfaceTargets t = surfaceTargets(s.world, UninformedSearchParams{});
  EXPECT_EQ(seenSampleFraction(t, {}, s.robot.frustum), 0.0);
  const CameraPoses start = camerasAt(s, atStart(s));
  std::vector<bool> samples(t.samples_W.size(), false);
  for (const int target : targetsSeenBy(t, start, s.robot.frustum)) samples[target / 4] = true;
  const double expected = static_cast<double>(std::count(samples.begin(), samples.end(), true)) /
                          static_cast<double>(samples.size());
  ASSERT_GT(expected, 0.0);
  ASSERT_LT(expected, 1.0);
  EXPECT_DOUBLE_EQ(*seenSampleFraction(t, {start, start}, s.robot.frustum), expected);
  EXPECT_FALSE(seenSampleFraction(SurfaceTargets{}, {start}, s.robot.frustum).has_value());
}

TEST(SurfaceCoverage, AWallHidesTheSamplesBehindIt) {
  Scenario s = tableScenario();
  const RobotConfiguration start = atStart(s);
  const SurfaceTargets open = surfaceTargets(s.world, UninformedSearchParams{});
  ASSERT_FALSE(targetsSeenBy(open, camerasAt(s, start), s.robot.frustum).empty());
  s.world.walls.push_back({{1.5, 2.4}, {4.5, 2.4}, 0.1, 2.5});  // between robot and table
  const SurfaceTargets walled = surfaceTargets(s.world, UninformedSearchParams{});
  EXPECT_TRUE(targetsSeenBy(walled, camerasAt(s, start), s.robot.frustum).empty());
}

TEST(SurfaceCoverage, CandidateViewsAreFreeAndSeeWhatTheyList) {
  const Scenario s = tableScenario();
  FakeRobot robot(s, s.constellations.front(),
                  std::make_shared<const IdentityCatalogue>(catalogueOf(s)));
  const UninformedSearchParams params;
  const SurfaceTargets t = surfaceTargets(s.world, params);
  const RobotConfiguration start = atStart(s);
  const CandidateViews views =
      candidateViews(s.known(), robot.occupancyGrid(), {start.x, start.y}, t, params);
  ASSERT_FALSE(views.views.empty());
  EXPECT_GT(views.positions, 0);
  EXPECT_GT(views.sphere_views, 0);
  const OccupancyGrid inflated = robot.occupancyGrid().inflated(s.robot.radius + params.clearance);
  for (const CandidateView& v : views.views) {
    EXPECT_EQ(inflated.stateAt(v.position_W), CellState::Free);
    EXPECT_FALSE(v.targets.empty());
    // Each listed target is seen by the view's cameras at tilt 0's pivot height rule: a real
    // camera at that view sees every listed sample (the side may differ with the tilt).
    const auto seen = targetsSeenBy(
        t, camerasAt(s, {v.position_W.x(), v.position_W.y(), v.heading, v.view.pan, v.view.tilt}),
        s.robot.frustum);
    for (const int target : v.targets)
      EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [&](int u) { return u / 4 == target / 4; }))
          << "sample " << target / 4;
  }
}

}  // namespace
}  // namespace asr::testing
