// The drop family's placements: dropped objects come to rest upright on a furniture top, inside
// nothing; the same seed drops them the same way; a share drops that many and leaves the rest;
// nothing to land on is a failure with a reason.
#include "sim/evaluation/drop_placement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/world/support_inference.h"
#include "sim/physics/collision_world.h"
#include "sim/scenario_checks.h"

namespace asr::sim {
namespace {

struct Loaded {
  MeshLibrary meshes;
  Scenario s;
  StaticWorld statics;
  explicit Loaded(const std::string& file)
      : s(loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/" + file, meshes)),
        statics(s, meshes) {}
};

Loaded& c2() {
  static Loaded l("C2.yaml");
  return l;
}

double tiltFromVertical(const PlacedObject& o, const Eigen::Vector3d& up_O) {
  return std::acos(std::clamp((o.X_WO.linear() * up_O).z(), -1.0, 1.0));
}

TEST(DropPlacement, DroppedObjectsRestUprightOnAFurnitureTopInsideNothing) {
  Loaded& l = c2();
  const Constellation& base = *l.s.findConstellation(3);
  std::set<std::string> furniture;
  for (const Furniture& f : l.s.world.furniture) furniture.insert(f.name);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    const DroppedObjects d = dropObjects(l.s, base, l.statics, 1.0, rng);
    ASSERT_TRUE(d.failure.empty()) << d.failure;
    ASSERT_EQ(d.objects.size(), base.objects.size());
    EXPECT_EQ(d.dropped.size(), base.objects.size());
    Constellation placed = base;
    placed.objects = d.objects;
    const CollisionWorld world(l.s, placed, l.meshes);
    EXPECT_TRUE(world.objectPenetrations(0.01, true).empty());
    for (std::size_t i = 0; i < d.objects.size(); ++i) {
      const PlacedObject& o = d.objects[i];
      const std::string name = o.type + "/" + o.id;
      SCOPED_TRACE(name);
      EXPECT_NE(d.note.find(name + " on "), std::string::npos) << d.note;
      EXPECT_LT(tiltFromVertical(o, upAxis(base.objects[i])), kUprightToleranceRad);
      // Under the middle of its base, in the world without it: the top of a piece of furniture
      // within a few millimetres, above the floor.
      Constellation others = placed;
      others.objects.erase(others.objects.begin() + static_cast<std::ptrdiff_t>(i));
      const CollisionWorld without(l.s, others, l.meshes);
      const Eigen::AlignedBox3d box = worldBox(l.s.findType(o.type)->boxO(), o.X_WO);
      EXPECT_GT(box.min().z(), 0.01) << d.note;
      const Eigen::Vector3d mid(box.center().x(), box.center().y(), box.min().z() + 0.02);
      const auto hit = without.castRay(mid, mid - Eigen::Vector3d(0, 0, 0.1));
      ASSERT_TRUE(hit) << d.note;
      EXPECT_TRUE(furniture.count(hit->owner)) << hit->owner;
      EXPECT_GT(hit->normal_W.z(), std::cos(kTopNormalRad));
      EXPECT_NEAR(hit->point_W.z(), box.min().z(), 0.005);
    }
  }
}

TEST(DropPlacement, TheSameSeedDropsTheSameWay) {
  Loaded& l = c2();
  const Constellation& base = *l.s.findConstellation(3);
  auto drop = [&](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    return dropObjects(l.s, base, l.statics, 1.0, rng);
  };
  const DroppedObjects a = drop(7), b = drop(7), other = drop(8);
  EXPECT_EQ(a.note, b.note);
  EXPECT_EQ(a.dropped, b.dropped);
  for (std::size_t i = 0; i < a.objects.size(); ++i)
    EXPECT_EQ(a.objects[i].X_WO.matrix(), b.objects[i].X_WO.matrix()) << i;
  EXPECT_NE(a.note, other.note);
}

TEST(DropPlacement, AShareDropsThatManyObjectsAndLeavesTheOthersWhereTheyStand) {
  Loaded& l = c2();
  const Constellation& base = *l.s.findConstellation(3);
  std::mt19937_64 rng_half(5), rng_all(5), rng_none(5);
  const DroppedObjects half = dropObjects(l.s, base, l.statics, 0.5, rng_half);
  const DroppedObjects all = dropObjects(l.s, base, l.statics, 1.0, rng_all);
  ASSERT_TRUE(half.failure.empty()) << half.failure;
  ASSERT_EQ(half.dropped.size(), 4u);  // round(0.5 * 7)
  // The same random order at every share: a larger one drops the same objects first, and more.
  EXPECT_TRUE(std::equal(half.dropped.begin(), half.dropped.end(), all.dropped.begin()));
  for (std::size_t i = 0; i < base.objects.size(); ++i) {
    const bool dropped = std::count(half.dropped.begin(), half.dropped.end(), int(i)) > 0;
    EXPECT_EQ(half.objects[i].X_WO.matrix() == base.objects[i].X_WO.matrix(), !dropped) << i;
  }
  const DroppedObjects none = dropObjects(l.s, base, l.statics, 0.0, rng_none);
  EXPECT_TRUE(none.dropped.empty());
  EXPECT_TRUE(none.note.empty());
  for (std::size_t i = 0; i < base.objects.size(); ++i)
    EXPECT_EQ(none.objects[i].X_WO.matrix(), base.objects[i].X_WO.matrix());
}

// A room whose only furniture is `stool`, with one 10 cm box on the floor to drop.
Scenario roomWith(const std::optional<Eigen::Vector3d>& stool) {
  Scenario s;
  s.world.room_size = Eigen::Vector3d(4, 4, 2.5);
  if (stool) {
    Furniture f;
    f.name = "stool";
    f.kind = FurnitureKind::Box;
    f.X_WF = makePlanarPose(2, 2, 0);
    f.size = *stool;
    s.world.furniture.push_back(f);
  }
  ObjectType box;
  box.name = "box";
  box.size = Eigen::Vector3d(0.1, 0.1, 0.1);
  s.object_types.push_back(box);
  return s;
}

TEST(DropPlacement, WhereNothingCanLandTheReasonIsGiven) {
  MeshLibrary meshes;
  Constellation c;
  c.objects.push_back({"box", "1", makePlanarPose(1, 1, 0)});
  {
    const Scenario s = roomWith(std::nullopt);
    const StaticWorld statics(s, meshes);
    std::mt19937_64 rng(1);
    const DroppedObjects d = dropObjects(s, c, statics, 1.0, rng);
    EXPECT_TRUE(d.objects.empty());
    EXPECT_NE(d.failure.find("no furniture"), std::string::npos) << d.failure;
  }
  {
    // The stool's top taken: a lid wider than it lands on it first and the box finds no top
    // free of it, or the box first and then no drop of the lid fits beside it.
    Scenario s = roomWith(Eigen::Vector3d(0.4, 0.4, 0.5));
    ObjectType lid;
    lid.name = "lid";
    lid.size = Eigen::Vector3d(0.5, 0.5, 0.02);
    s.object_types.push_back(lid);
    Constellation two = c;
    two.objects.push_back({"lid", "1", makePlanarPose(3, 3, 0)});
    const StaticWorld statics(s, meshes);
    std::mt19937_64 rng(1);
    const DroppedObjects d = dropObjects(s, two, statics, 1.0, rng, 50);
    EXPECT_TRUE(d.objects.empty());
    EXPECT_NE(d.failure.find("in 50 draws came to rest upright on furniture"), std::string::npos)
        << d.failure;
  }
  {
    // A 40 cm stool holds it.
    const Scenario s = roomWith(Eigen::Vector3d(0.4, 0.4, 0.5));
    const StaticWorld statics(s, meshes);
    std::mt19937_64 rng(1);
    const DroppedObjects d = dropObjects(s, c, statics, 1.0, rng, 50);
    ASSERT_TRUE(d.failure.empty()) << d.failure;
    EXPECT_NEAR(d.objects[0].X_WO.translation().z(), 0.5, 3e-3);
    EXPECT_EQ(d.note, "dropped: box/1 on stool");
  }
}

}  // namespace
}  // namespace asr::sim
