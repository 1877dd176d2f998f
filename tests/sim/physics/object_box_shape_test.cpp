// A `box` type collides as its box wherever it lies relative to the object's origin: the origin
// above a table top with the box reaching into it is a penetration, and rays hit the box, not
// the origin.
#include <gtest/gtest.h>

#include "sim/physics/collision_world.h"

namespace asr::sim {
namespace {

// A table 0.75 m high at (2, 2) and an object type whose 0.1 m box hangs 0.05 .. 0.15 m below
// its origin (as the original's cups have their origin inside, above their base).
Scenario tableAndHangingBox() {
  Scenario s;
  s.world.room_size = Eigen::Vector3d(4, 4, 2.5);
  Furniture table;
  table.name = "table";
  table.kind = FurnitureKind::Table;
  table.X_WF = makePlanarPose(2, 2, 0);
  table.size = Eigen::Vector3d(1.0, 0.6, 0.75);
  s.world.furniture.push_back(table);
  ObjectType t;
  t.name = "hanging";
  t.box =
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.05, -0.05, -0.15), Eigen::Vector3d(0.05, 0.05, -0.05));
  t.size = t.box->sizes();
  s.object_types.push_back(t);
  return s;
}

Constellation withOriginAt(double z) {
  Constellation c;
  c.objects.push_back({"hanging", "1", makePlanarPose(2, 2, 0.3, z)});
  return c;
}

TEST(ObjectBoxShape, StandsOnTheTableWithItsBoxBottom) {
  MeshLibrary meshes;
  // box bottom at 0.9 - 0.15 = 0.75: standing on the top
  const CollisionWorld standing(tableAndHangingBox(), withOriginAt(0.9), meshes);
  EXPECT_TRUE(standing.objectPenetrations().empty());
  // box bottom at 0.70: 5 cm into the top, although the origin (0.85) is above it
  const CollisionWorld sunk(tableAndHangingBox(), withOriginAt(0.85), meshes);
  const auto p = sunk.objectPenetrations();
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].a, "hanging/1");
  EXPECT_EQ(p[0].b, "table");
  EXPECT_NEAR(p[0].depth, 0.05, 5e-3);
}

TEST(ObjectBoxShape, RaysHitTheBoxNotTheOrigin) {
  MeshLibrary meshes;
  const CollisionWorld w(tableAndHangingBox(), withOriginAt(0.9), meshes);
  const auto hit = w.castRay({2, 2, 2}, {2, 2, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->owner, "hanging/1");
  EXPECT_NEAR(hit->point_W.z(), 0.85, 2e-3);  // the box's top, 5 cm below the origin
}

}  // namespace
}  // namespace asr::sim
