// ASR's direct search on the test world: views mark what they saw, the next view adds at least
// min_new_targets uncovered targets, predictions of missing objects draw it, unreachable places
// are not chosen again, and the search ends when the table is covered.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "core/asr/direct_search.h"
#include "core/scenario/scenario_catalogue.h"
#include "tests/core/asr/fake_robot.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

struct DirectSetup {
  Scenario scenario = tableScenario();
  std::shared_ptr<const IdentityCatalogue> ids =
      std::make_shared<const IdentityCatalogue>(catalogueOf(scenario));
  FakeRobot robot{scenario, scenario.constellations.front(), ids};
  DirectSearch search{scenario.known(), surfaceTargets(scenario.world, {}),
                      UninformedSearchParams{}, 0.5};
  ObjectId c = *ids->findObject("c", "1");
  RobotConfiguration start() const {
    return configurationOf(scenario.constellations.front().robot_start);
  }
  CameraPoses camerasAt(const RobotConfiguration& q) const {
    return cameraPoses(scenario.robot.mount, q);
  }
  // The targets a detection at `q` saw.
  std::vector<int> seenAt(const RobotConfiguration& q) const {
    return targetsSeenBy(search.targets(), camerasAt(q), scenario.robot.frustum);
  }
};

TEST(DirectSearch, AViewCoversWhatItSawOnce) {
  DirectSetup d;
  EXPECT_EQ(d.search.coveredTargets(), 0);
  EXPECT_EQ(d.search.targetCount(), 144);
  const int seen = static_cast<int>(
      targetsSeenBy(d.search.targets(), d.camerasAt(d.start()), d.scenario.robot.frustum).size());
  ASSERT_GT(seen, 0);
  EXPECT_EQ(d.search.markSeen(d.seenAt(d.start())), seen);
  EXPECT_EQ(d.search.coveredTargets(), seen);
  EXPECT_EQ(d.search.markSeen(d.seenAt(d.start())), 0);
}

// Views that add min_new_targets come first, then those that add fewer (at least one), so that
// small surfaces are searched too; looking there covers them; the search ends when no view adds
// any, long before the candidates run out.
TEST(DirectSearch, CoversTheTableViewByViewAndEnds) {
  DirectSetup d;
  RobotConfiguration at = d.start();
  d.search.markSeen(d.seenAt(at));
  int views = 0, small = 0, covered = d.search.coveredTargets();
  while (auto v = d.search.next(d.robot.occupancyGrid(), at, {d.c}, 3.0)) {
    ASSERT_LT(++views, 200);
    EXPECT_GE(v->new_targets, 1);
    if (small > 0) {  // once no view added enough, none does again: coverage only grows
      EXPECT_LT(v->new_targets, UninformedSearchParams{}.min_new_targets) << "view " << views;
    }
    small += v->new_targets < UninformedSearchParams{}.min_new_targets ? 1 : 0;
    EXPECT_DOUBLE_EQ(v->weighted_gain, v->new_targets) << "no predictions: every target weighs 1";
    EXPECT_GE(v->cost_s, 3.0);  // travel (none for a PTU turn) plus detection
    at = v->goal;
    d.search.markSeen(d.seenAt(at));
    d.search.markSearched(v->index);
    EXPECT_GE(d.search.coveredTargets(), covered + v->new_targets) << "view " << views;
    covered = d.search.coveredTargets();
  }
  EXPECT_GT(views - small, 3);
  EXPECT_GT(small, 0);
  EXPECT_GT(covered, d.search.targetCount() / 2);
}

// A bonus on samples a view holds makes it worth taking though it adds no uncovered target.
TEST(DirectSearch, ABonusWhereAScenesMayStillBeBringsTheSearchBack) {
  DirectSetup d;
  const int samples = static_cast<int>(d.search.targets().samples_W.size());
  // Everything covered: without a bonus no view is left.
  for (int t = 0; t < d.search.targetCount(); t += 4) d.search.markSeen({t, t + 1, t + 2, t + 3});
  EXPECT_FALSE(d.search.next(d.robot.occupancyGrid(), d.start(), {d.c}, 3.0));
  std::vector<double> bonus(static_cast<std::size_t>(samples), 0.0);
  bonus[0] = DirectSearch::kMinBonus;
  const auto v = d.search.next(d.robot.occupancyGrid(), d.start(), {d.c}, 3.0, bonus);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->new_targets, 0);
  EXPECT_DOUBLE_EQ(v->weighted_gain, DirectSearch::kMinBonus);
  bonus[0] = DirectSearch::kMinBonus / 2;  // below the threshold: not worth a view
  EXPECT_FALSE(d.search.next(d.robot.occupancyGrid(), d.start(), {d.c}, 3.0, bonus));
}

// Predictions of a missing object near the table's +x end make the targets there weigh 2: the
// first view looks there, not at the nearer -x end it looks at without them.
TEST(DirectSearch, PredictionsOfMissingObjectsDrawTheSearch) {
  DirectSetup plain, drawn;
  const Eigen::Vector3d hint(3.9, 2.8, 0.8);
  drawn.search.addPredictions(drawn.c, {hint});
  const auto first = [](DirectSetup& d) {
    d.search.markSeen(d.seenAt(d.start()));
    return d.search.next(d.robot.occupancyGrid(), d.start(), {d.c}, 3.0);
  };
  const auto without = first(plain), with = first(drawn);
  ASSERT_TRUE(without && with);
  EXPECT_GT(with->weighted_gain, with->new_targets);
  const auto nearHint = [&](const DirectSetup& d, const DirectView& v) {
    bool near = false;
    const auto targets =
        targetsSeenBy(d.search.targets(), d.camerasAt(v.goal), d.scenario.robot.frustum);
    for (const int t : targets)
      near = near || (d.search.targets().samples_W[t / 4] - hint).norm() <= 0.5;
    return near;
  };
  EXPECT_TRUE(nearHint(drawn, *with));
  EXPECT_FALSE(nearHint(plain, *without));
  // Once the object is found (no longer missing), its predictions weigh nothing.
  const auto found = drawn.search.next(drawn.robot.occupancyGrid(), drawn.start(), {}, 3.0);
  ASSERT_TRUE(found);
  EXPECT_DOUBLE_EQ(found->weighted_gain, found->new_targets);
  EXPECT_FALSE(drawn.search.promisingSamples({drawn.c}).empty());
  EXPECT_TRUE(drawn.search.promisingSamples({}).empty());
}

TEST(DirectSearch, AnUnreachablePlaceIsNotChosenAgain) {
  DirectSetup d;
  const auto v = d.search.next(d.robot.occupancyGrid(), d.start(), {d.c}, 3.0);
  ASSERT_TRUE(v);
  d.search.retireUnreachable(v->index);
  for (int k = 0; k < 5; ++k) {
    const auto w = d.search.next(d.robot.occupancyGrid(), d.start(), {d.c}, 3.0);
    ASSERT_TRUE(w);
    EXPECT_FALSE(w->goal.x == v->goal.x && w->goal.y == v->goal.y);
    d.search.markSeen(d.seenAt(w->goal));
  }
  EXPECT_THROW(d.search.retireUnreachable(-1), std::out_of_range);
  EXPECT_THROW(d.search.markSearched(1 << 30), std::out_of_range);
}

TEST(DirectSearch, BadRadiusThrows) {
  const Scenario s = tableScenario();
  EXPECT_THROW(DirectSearch(s.known(), surfaceTargets(s.world, {}), UninformedSearchParams{}, 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace asr::testing
