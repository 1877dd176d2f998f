#include "sim/physics/world_shapes.h"

#include <gtest/gtest.h>

#include "sim/physics/collision_world.h"
#include "tests/sim/physics/same_answers.h"
#include "tests/sim/robot/sim_test_world.h"

namespace asr::sim {
namespace {

// The table room with a second, mesh-shaped type and two objects of it beside the box.
Scenario roomWithTwoTypes() {
  Scenario s = testing::tableRoom();
  ObjectType cup;
  cup.name = "cup";
  cup.mesh_path = std::string(ASR_SOURCE_DIR) + "/assets/objects/cup.obj";
  s.object_types.push_back(cup);
  return s;
}

Constellation boxAndCups(double shift) {
  Constellation c = testing::southOfTable();
  c.objects.push_back({"cup", "1", makePlanarPose(2.4 + shift, 2.0, 0.3, 0.75)});
  c.objects.push_back({"cup", "2", makePlanarPose(3.6, 2.1 - shift, -1.0, 0.75)});
  return c;
}

TEST(WorldShapes, HoldsTheStaticBodiesAndTheTypes) {
  MeshLibrary meshes;
  const Scenario s = roomWithTwoTypes();
  const WorldShapes all(s, meshes);
  EXPECT_EQ(all.staticBodyCount(), 1 + 4 + 5);  // floor, walls, table top and legs
  EXPECT_TRUE(all.hasType("box"));
  EXPECT_TRUE(all.hasType("cup"));
  const WorldShapes boxes_only(s, testing::southOfTable(), meshes);
  EXPECT_TRUE(boxes_only.hasType("box"));
  EXPECT_FALSE(boxes_only.hasType("cup"));
  Constellation unknown = testing::southOfTable();
  unknown.objects[0].type = "vase";
  EXPECT_THROW(WorldShapes(s, unknown, meshes), std::invalid_argument);
  EXPECT_THROW(CollisionWorld(std::make_shared<const WorldShapes>(s, meshes), unknown),
               std::invalid_argument);
}

TEST(WorldShapes, WorldsSharingThemAnswerAsWorldsWithShapesOfTheirOwn) {
  MeshLibrary meshes;
  const Scenario s = roomWithTwoTypes();
  auto shapes = std::make_shared<const WorldShapes>(s, meshes);
  for (const double shift : {0.0, 0.05}) {
    const Constellation c = boxAndCups(shift);
    const CollisionWorld shared(shapes, c);
    const CollisionWorld own(s, c, meshes);
    EXPECT_EQ(shared.staticBodyCount(), shapes->staticBodyCount());
    testing::expectSameAnswers(shared, own, s.world.room_size, c);
  }
}

TEST(WorldShapes, TheWorldKeepsThemAlive) {
  MeshLibrary meshes;
  const Scenario s = roomWithTwoTypes();
  auto shapes = std::make_shared<const WorldShapes>(s, meshes);
  const CollisionWorld world(shapes, boxAndCups(0));
  shapes.reset();
  const auto hit = world.castRay({2.4, 2.0, 2.0}, {2.4, 2.0, 0.0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->owner, "cup/1");
}

TEST(CollisionWorld, NoBoxTestOutsideAnObjectsReachMeetsTheObject) {
  MeshLibrary meshes;
  const Scenario s = roomWithTwoTypes();
  auto shapes = std::make_shared<const WorldShapes>(s, meshes);
  const Constellation c = boxAndCups(0);
  const CollisionWorld with(shapes, c), without(shapes, Constellation{});
  for (int i = 0; i < with.objectCount(); ++i) {
    const Eigen::AlignedBox3d reach = with.objectReach(i);
    const Eigen::Vector3d at = c.objects[i].X_WO.translation();
    EXPECT_TRUE(reach.contains(at + Eigen::Vector3d(0, 0, 0.01))) << i;
    EXPECT_LT(reach.sizes().maxCoeff(), 0.5) << i;  // an object's size plus Bullet's margins
    // A 2 cm box probe swept through the object just above the table top: inside the reach it
    // meets the object, outside it answers as the world without objects.
    int met = 0;
    for (double dx = -0.4; dx <= 0.4; dx += 0.01) {
      const Eigen::Vector3d lo = at + Eigen::Vector3d(dx, -0.01, 0.01);
      const Eigen::Vector3d hi = lo + Eigen::Vector3d(0.02, 0.02, 0.02);
      if (Eigen::AlignedBox3d(lo, hi).intersects(reach)) {
        met += with.boxCollides(lo, hi);
        continue;
      }
      EXPECT_EQ(with.boxCollides(lo, hi), without.boxCollides(lo, hi)) << i << " " << dx;
    }
    EXPECT_GT(met, 0) << i;
  }
  EXPECT_THROW(with.objectReach(3), std::out_of_range);
}

}  // namespace
}  // namespace asr::sim
