#include "sim/physics/collision_world.h"

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

// A 4 m x 4 m room with one table at (2, 2) and a box-shaped object standing on it.
Scenario tableScenario() {
  Scenario s;
  s.world.room_size = Eigen::Vector3d(4, 4, 2.5);
  Furniture table;
  table.name = "table";
  table.kind = FurnitureKind::Table;
  table.X_WF = makePlanarPose(2, 2, 0);
  table.size = Eigen::Vector3d(1.0, 0.6, 0.75);
  s.world.furniture.push_back(table);
  ObjectType box;
  box.name = "box";
  box.size = Eigen::Vector3d(0.1, 0.1, 0.2);
  s.object_types.push_back(box);
  return s;
}

Constellation withBoxAt(double z) {
  Constellation c;
  c.objects.push_back({"box", "1", makePlanarPose(2, 2, 0.3, z)});
  return c;
}

TEST(CollisionWorld, CountsBodies) {
  MeshLibrary meshes;
  const CollisionWorld w(tableScenario(), withBoxAt(0.75), meshes);
  EXPECT_EQ(w.objectCount(), 1);
  EXPECT_EQ(w.staticBodyCount(), 1 + 4 + 5);  // floor, walls, table top and legs
}

TEST(CollisionWorld, RayHitsTheObjectOnTheTableThenTheTableTop) {
  MeshLibrary meshes;
  const CollisionWorld w(tableScenario(), withBoxAt(0.75), meshes);
  const auto on_object = w.castRay({2, 2, 2}, {2, 2, 0});
  ASSERT_TRUE(on_object);
  EXPECT_EQ(on_object->owner, "box/1");
  EXPECT_NEAR(on_object->point_W.z(), 0.95, 2e-3);
  const auto on_table = w.castRay({2.4, 2, 2}, {2.4, 2, 0});
  ASSERT_TRUE(on_table);
  EXPECT_EQ(on_table->owner, "table");
  EXPECT_NEAR(on_table->point_W.z(), 0.75, 1e-3);
  EXPECT_FALSE(w.castRay({0.5, 0.5, 2}, {0.5, 0.5, 0.5}));
}

TEST(CollisionWorld, CylinderCollidesWithFurnitureAndWallsOnly) {
  MeshLibrary meshes;
  const CollisionWorld w(tableScenario(), withBoxAt(0.75), meshes);
  EXPECT_TRUE(w.cylinderCollides(2.0, 2.0, 0.3, 1.4));   // under the table
  EXPECT_TRUE(w.cylinderCollides(2.0, 1.5, 0.3, 1.4));   // against its edge
  EXPECT_FALSE(w.cylinderCollides(2.0, 1.0, 0.3, 1.4));  // in front of it
  EXPECT_TRUE(w.cylinderCollides(0.1, 2.0, 0.3, 1.4));   // into the west wall
  EXPECT_FALSE(w.cylinderCollides(0.35, 2.0, 0.3, 1.4));
}

TEST(CollisionWorld, ObjectRestingOnTheTableDoesNotPenetrate) {
  MeshLibrary meshes;
  EXPECT_TRUE(
      CollisionWorld(tableScenario(), withBoxAt(0.75), meshes).objectPenetrations().empty());
}

TEST(CollisionWorld, ObjectSunkIntoTheTableIsReported) {
  MeshLibrary meshes;
  const auto p = CollisionWorld(tableScenario(), withBoxAt(0.70), meshes).objectPenetrations();
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE((p[0].a == "box/1" && p[0].b == "table") || (p[0].b == "box/1" && p[0].a == "table"));
  EXPECT_NEAR(p[0].depth, 0.05, 5e-3);
}

TEST(CollisionWorld, MeshObjectIsItsConvexHull) {
  Scenario s = tableScenario();
  s.object_types[0].mesh_path = std::string(ASR_SOURCE_DIR) + "/assets/objects/box_big_red.obj";
  MeshLibrary meshes;
  const CollisionWorld w(s, withBoxAt(0.75), meshes);
  const auto hit = w.castRay({2, 2, 2}, {2, 2, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->owner, "box/1");
  EXPECT_NEAR(hit->point_W.z(), 0.85, 3e-3);  // the big red box is 0.10 m high
}

TEST(CollisionWorld, SegmentBlockedIgnoresTheExceptedObjectOnly) {
  MeshLibrary meshes;
  const CollisionWorld w(tableScenario(), withBoxAt(0.75), meshes);
  const int box = w.objectIndex("box/1");
  EXPECT_EQ(box, 0);
  EXPECT_EQ(w.objectIndex("box/2"), -1);
  // From above into the box's centre: blocked by the box itself unless it is excepted.
  EXPECT_TRUE(w.segmentBlocked({2, 2, 2}, {2, 2, 0.85}));
  EXPECT_FALSE(w.segmentBlocked({2, 2, 2}, {2, 2, 0.85}, box));
  // Through the box down to below the table top: the table still blocks.
  EXPECT_TRUE(w.segmentBlocked({2, 2, 2}, {2, 2, 0.7}, box));
  EXPECT_FALSE(w.segmentBlocked({0.5, 0.5, 2}, {0.5, 0.5, 0.5}));
}

}  // namespace
}  // namespace asr::sim
