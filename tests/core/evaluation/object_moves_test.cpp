#include "core/evaluation/object_moves.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angles.h"
#include "core/geometry/pose.h"
#include "tests/core/asr/test_world.h"

namespace asr::evaluation {
namespace {

double yawOf(const Pose3& X) { return std::atan2(X.linear()(1, 0), X.linear()(0, 0)); }

// The test world with a shelf (boards at 0.5 and 1.0 m) holding one more box on its upper board.
Scenario worldWithShelf() {
  Scenario s = testing::tableScenario();
  Furniture shelf;
  shelf.name = "shelf";
  shelf.kind = FurnitureKind::Shelf;
  shelf.X_WF = makePlanarPose(5.5, 1.0, 0);
  shelf.size = {0.6, 1.0, 1.5};
  shelf.shelf_levels = {0.5, 1.0};
  s.world.furniture.push_back(shelf);
  ObjectType tea = s.object_types.front();
  tea.name = "tea";
  s.object_types.push_back(tea);
  s.constellations.front().objects.push_back({"tea", "1", makePlanarPose(5.5, 1.1, 0.3, 1.0)});
  return s;
}

class ObjectMoves : public ::testing::Test {
 protected:
  Scenario s = worldWithShelf();
  const Constellation& c = s.constellations.front();
  std::vector<SupportSurface> surfaces = supportSurfaces(s.world);
};

TEST_F(ObjectMoves, FindsTheSurfaceEveryObjectStandsOn) {
  ASSERT_EQ(c.objects.size(), 4u);
  for (int i = 0; i < 3; ++i) {
    const auto k = standingSurface(surfaces, c.objects[i]);
    ASSERT_TRUE(k);
    EXPECT_EQ(surfaces[*k].furniture, "table");
  }
  const auto tea = standingSurface(surfaces, c.objects[3]);
  ASSERT_TRUE(tea);
  EXPECT_EQ(surfaces[*tea].furniture, "shelf");
  EXPECT_DOUBLE_EQ(surfaces[*tea].X_WS.translation().z(), 1.0);
  PlacedObject floating = c.objects[0];
  floating.X_WO.translation().z() = 1.2;
  EXPECT_FALSE(standingSurface(surfaces, floating));
}

TEST_F(ObjectMoves, ShiftMovesEachObjectWithinItsAmplitudeAndKeepsItOnItsSurface) {
  const FamilyAmplitude a = amplitudeAt(Family::Shift, 1.0);
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    std::mt19937_64 rng(seed);
    const MovedObjects m = moveObjects(s, c, Family::Shift, a, rng);
    ASSERT_TRUE(m.failure.empty()) << m.failure;
    ASSERT_EQ(m.objects.size(), c.objects.size());
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
      const Pose3& before = c.objects[i].X_WO;
      const Pose3& after = m.objects[i].X_WO;
      EXPECT_EQ(after.translation().z(), before.translation().z());
      EXPECT_LE((after.translation() - before.translation()).norm(), a.shift_m + 1e-12);
      EXPECT_LE(std::abs(angleDifference(yawOf(after), yawOf(before))), a.turn_max_rad + 1e-9);
      EXPECT_NEAR(after.linear()(2, 2), 1.0, 1e-12);  // still upright
      const auto k = standingSurface(surfaces, m.objects[i]);
      ASSERT_TRUE(k);
      EXPECT_EQ(*k, *standingSurface(surfaces, c.objects[i]));
      EXPECT_TRUE(footprintOnSurface(surfaces[*k], *s.findType(c.objects[i].type), m.objects[i]));
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_FALSE(objectsOverlap(*s.findType(m.objects[i].type), m.objects[i],
                                    *s.findType(m.objects[j].type), m.objects[j]));
    }
  }
}

TEST_F(ObjectMoves, SameSeedSameVariant) {
  std::mt19937_64 a(11), b(11);
  const auto ma = moveObjects(s, c, Family::Group, amplitudeAt(Family::Group, 1.0), a);
  const auto mb = moveObjects(s, c, Family::Group, amplitudeAt(Family::Group, 1.0), b);
  for (std::size_t i = 0; i < ma.objects.size(); ++i)
    EXPECT_TRUE(ma.objects[i].X_WO.isApprox(mb.objects[i].X_WO, 0.0));
}

TEST_F(ObjectMoves, GroupKeepsTheRelativePosesOnEachSurface) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    const MovedObjects m = moveObjects(s, c, Family::Group, amplitudeAt(Family::Group, 1.0), rng);
    ASSERT_TRUE(m.failure.empty()) << m.failure;
    // The three boxes on the table keep their poses relative to each other.
    for (int i = 1; i < 3; ++i) {
      const Pose3 before = relativePose(c.objects[0].X_WO, c.objects[i].X_WO);
      const Pose3 after = relativePose(m.objects[0].X_WO, m.objects[i].X_WO);
      EXPECT_TRUE(after.isApprox(before, 1e-9)) << "seed " << seed;
    }
    const double turn = angleDifference(yawOf(m.objects[0].X_WO), yawOf(c.objects[0].X_WO));
    EXPECT_LE(std::abs(turn), degToRad(25) + 1e-9);
    for (std::size_t i = 0; i < m.objects.size(); ++i)
      EXPECT_TRUE(standingSurface(surfaces, m.objects[i]));
  }
}

TEST_F(ObjectMoves, RotateTurnsOneGroupWithinItsRangeAndLeavesTheRest) {
  int table_turned = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    std::mt19937_64 rng(seed);
    const MovedObjects m = moveObjects(s, c, Family::Rotate, amplitudeAt(Family::Rotate, 1.0), rng);
    ASSERT_TRUE(m.failure.empty()) << m.failure;
    const bool table = m.moved_group == "table";
    EXPECT_TRUE(table || m.moved_group == "shelf") << m.moved_group;
    table_turned += table;
    for (std::size_t i = 0; i < m.objects.size(); ++i) {
      const bool moved = (i < 3) == table;
      const double turn = angleDifference(yawOf(m.objects[i].X_WO), yawOf(c.objects[i].X_WO));
      if (!moved) {
        EXPECT_TRUE(m.objects[i].X_WO.isApprox(c.objects[i].X_WO, 0.0));
        continue;
      }
      EXPECT_GE(std::abs(turn), degToRad(10) - 1e-9);
      EXPECT_LE(std::abs(turn), degToRad(20) + 1e-9);
    }
  }
  EXPECT_GT(table_turned, 5);  // both groups are chosen
  EXPECT_LT(table_turned, 35);
}

TEST_F(ObjectMoves, StartAndBlindLeaveTheObjectsAloneDropAndPresenceRefused) {
  for (Family f : {Family::Start, Family::Blind}) {
    std::mt19937_64 rng(1);
    const MovedObjects m = moveObjects(s, c, f, amplitudeAt(f, 0.0), rng);
    ASSERT_EQ(m.objects.size(), c.objects.size());
    for (std::size_t i = 0; i < m.objects.size(); ++i)
      EXPECT_TRUE(m.objects[i].X_WO.isApprox(c.objects[i].X_WO, 0.0));
  }
  std::mt19937_64 rng(1);
  EXPECT_THROW(moveObjects(s, c, Family::Drop, amplitudeAt(Family::Drop, 1.0), rng),
               std::invalid_argument);
  // Presence takes its objects from the constellations (presence_draw.h), moving none.
  EXPECT_THROW(moveObjects(s, c, Family::Presence, amplitudeAt(Family::Presence, 0.0), rng),
               std::invalid_argument);
}

TEST_F(ObjectMoves, ReportsAPlacementThatCannotBeFound) {
  // A box as large as the table top cannot turn without leaving it.
  Scenario big = s;
  big.object_types.front().size = {2.2, 0.8, 0.1};
  Constellation one = c;
  one.objects = {c.objects[0]};
  one.objects[0].X_WO = makePlanarPose(3.0, 3.0, 0, 0.75);
  std::mt19937_64 rng(1);
  const FamilyAmplitude turn_only{0.0, degToRad(10), degToRad(20)};
  const MovedObjects m = moveObjects(big, one, Family::Rotate, turn_only, rng, 50);
  EXPECT_FALSE(m.failure.empty());
  EXPECT_TRUE(m.objects.empty());
  EXPECT_NE(m.failure.find("50 draws"), std::string::npos) << m.failure;
}

TEST(ObjectOverlap, SeparatesFootprintsAndHeights) {
  ObjectType box;
  box.size = {0.2, 0.1, 0.1};
  const PlacedObject a{"b", "1", makePlanarPose(0, 0, 0, 0.75)};
  EXPECT_TRUE(objectsOverlap(box, a, box, {"b", "2", makePlanarPose(0.15, 0, 0, 0.75)}));
  EXPECT_FALSE(objectsOverlap(box, a, box, {"b", "2", makePlanarPose(0.25, 0, 0, 0.75)}));
  // Turned by 90 deg the second box's half-length along x is 0.05 m.
  EXPECT_FALSE(objectsOverlap(box, a, box, {"b", "2", makePlanarPose(0.16, 0, kPi / 2, 0.75)}));
  EXPECT_TRUE(objectsOverlap(box, a, box, {"b", "2", makePlanarPose(0.14, 0, kPi / 2, 0.75)}));
  EXPECT_FALSE(objectsOverlap(box, a, box, {"b", "2", makePlanarPose(0, 0, 0, 0.9)}));
}

}  // namespace
}  // namespace asr::evaluation
