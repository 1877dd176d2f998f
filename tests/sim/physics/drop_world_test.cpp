// Objects dropped with Bullet's dynamics: they fall, come to rest on what is under them, and the
// same drop gives the same rest pose.
#include "sim/physics/drop_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace asr::sim {
namespace {

// A 4 m x 4 m room with a table at (2, 2) (top at 0.75 m) and a shelf at (1, 3) with a board at
// 0.4 m; a tall box type and a flat one.
Scenario roomWithTableAndShelf() {
  Scenario s;
  s.world.room_size = Eigen::Vector3d(4, 4, 2.5);
  Furniture table;
  table.name = "table";
  table.kind = FurnitureKind::Table;
  table.X_WF = makePlanarPose(2, 2, 0);
  table.size = Eigen::Vector3d(1.0, 0.6, 0.75);
  Furniture shelf;
  shelf.name = "shelf";
  shelf.kind = FurnitureKind::Shelf;
  shelf.X_WF = makePlanarPose(1, 3, 0);
  shelf.size = Eigen::Vector3d(0.4, 0.8, 1.0);
  shelf.shelf_levels = {0.4};
  s.world.furniture = {table, shelf};
  ObjectType tall;
  tall.name = "tall";
  tall.size = Eigen::Vector3d(0.06, 0.06, 0.2);
  ObjectType flat;
  flat.name = "flat";
  flat.size = Eigen::Vector3d(0.2, 0.2, 0.02);
  s.object_types = {tall, flat};
  return s;
}

PlacedObject at(const std::string& type, const Eigen::Vector3d& p, double tilt_rad = 0.0) {
  PlacedObject o{type, "1", Pose3::Identity()};
  o.X_WO.linear() = Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  o.X_WO.translation() = p;
  return o;
}

double tiltOf(const PlacedObject& o) { return std::acos(std::clamp(o.X_WO(2, 2), -1.0, 1.0)); }

bool touches(const Landing& l, const std::string& owner) {
  return std::find(l.touching.begin(), l.touching.end(), owner) != l.touching.end();
}

struct World {
  MeshLibrary meshes;
  Scenario s = roomWithTableAndShelf();
  std::shared_ptr<const WorldShapes> shapes = std::make_shared<const WorldShapes>(s, meshes);
};

TEST(DropWorld, AnObjectDroppedOverTheTableComesToRestStandingOnIt) {
  World w;
  DropWorld world(w.shapes, {});
  const Landing l = world.drop(at("tall", {2.1, 2.0, 0.80}, 0.1));
  ASSERT_TRUE(l.at_rest) << l.steps << " steps";
  EXPECT_LT(l.steps, kMaxDropSteps);
  EXPECT_NEAR(l.object.X_WO.translation().z(), 0.75, 2e-3);
  EXPECT_LT(tiltOf(l.object), 0.02);  // tipped back onto its base
  EXPECT_TRUE(touches(l, "table"));
  EXPECT_FALSE(touches(l, "floor"));
}

TEST(DropWorld, AnObjectDroppedBesideTheTableLandsOnTheFloor) {
  World w;
  DropWorld world(w.shapes, {});
  const Landing l = world.drop(at("flat", {3.0, 1.0, 0.3}));
  ASSERT_TRUE(l.at_rest);
  EXPECT_NEAR(l.object.X_WO.translation().z(), 0.0, 2e-3);
  EXPECT_EQ(l.touching, std::vector<std::string>{"floor"});
}

TEST(DropWorld, AnObjectDroppedOverTheEdgeTipsOffTheTable) {
  World w;
  DropWorld world(w.shapes, {});
  // Its centre of mass 1 cm beyond the edge at x = 2.5, two thirds of its base over the table.
  const Landing l = world.drop(at("tall", {2.51, 2.0, 0.76}));
  EXPECT_TRUE(l.at_rest);
  EXPECT_TRUE(touches(l, "floor")) << l.object.X_WO.translation().transpose() << ", tilt "
                                   << tiltOf(l.object) << ", " << l.steps << " steps";
}

TEST(DropWorld, StandingObjectsAreLandedOnAndSeenByIsFree) {
  World w;
  const PlacedObject plate = at("flat", {2.0, 2.0, 0.75});
  DropWorld world(w.shapes, {plate});
  EXPECT_FALSE(world.isFree(at("tall", {2.0, 2.0, 0.76})));  // inside the plate
  EXPECT_TRUE(world.isFree(at("tall", {2.0, 2.0, 0.78})));
  EXPECT_FALSE(world.isFree(at("tall", {2.0, 2.0, 0.70})));  // inside the table top
  const Landing l = world.drop(at("tall", {2.0, 2.0, 0.80}));
  ASSERT_TRUE(l.at_rest);
  EXPECT_NEAR(l.object.X_WO.translation().z(), 0.77, 3e-3);
  EXPECT_EQ(l.touching, std::vector<std::string>{"flat/1"});

  // stand() fixes an object for the drops after it; a drop itself leaves nothing behind.
  EXPECT_TRUE(world.isFree(l.object));
  PlacedObject second = l.object;
  second.id = "2";
  world.stand(second);
  EXPECT_FALSE(world.isFree(l.object));
}

TEST(DropWorld, RaysDownFindTheTableTopAndTheShelfBoard) {
  World w;
  const DropWorld world(w.shapes, {});
  const auto top = world.castDown({2.2, 2.1, 1.0});
  ASSERT_TRUE(top);
  EXPECT_EQ(top->owner, "table");
  EXPECT_NEAR(top->point_W.z(), 0.75, 1e-3);
  EXPECT_GT(top->normal_W.z(), 0.99);
  const auto board = world.castDown({1.0, 3.0, 0.6});  // between the board and the shelf's top
  ASSERT_TRUE(board);
  EXPECT_EQ(board->owner, "shelf");
  EXPECT_GT(board->normal_W.z(), 0.99);
  EXPECT_GT(board->point_W.z(), 0.38);
  EXPECT_LT(board->point_W.z(), 0.45);
  const auto floor = world.castDown({3.5, 0.5, 1.0});
  ASSERT_TRUE(floor);
  EXPECT_EQ(floor->owner, "floor");

  const Eigen::AlignedBox3d table = world.boundsOf("table");
  EXPECT_NEAR(table.min().x(), 1.5, 1e-3);
  EXPECT_NEAR(table.max().z(), 0.75, 1e-3);
  EXPECT_TRUE(world.boundsOf("no such furniture").isEmpty());
}

// Mesh furniture is hollow to Bullet: only the ray up tells a point inside it from one above it.
TEST(DropWorld, APointInsideMeshFurnitureIsEnclosed) {
  MeshLibrary meshes;
  Scenario s = roomWithTableAndShelf();
  Furniture sideboard;  // a closed body from 0.08 m to 0.82 m on a plinth, its top to 0.85 m
  sideboard.name = "sideboard";
  sideboard.kind = FurnitureKind::Mesh;
  sideboard.mesh_path = std::string(ASR_SOURCE_DIR) + "/assets/furniture/sideboard.obj";
  sideboard.X_WF = makePlanarPose(2, 0.5, 0);
  s.world.furniture.push_back(sideboard);
  const DropWorld world(std::make_shared<const WorldShapes>(s, meshes), {});
  EXPECT_TRUE(world.enclosed({2.0, 0.5, 0.4}));
  EXPECT_FALSE(world.enclosed({2.0, 0.5, 1.0}));  // above its top
  EXPECT_FALSE(world.enclosed({3.5, 3.5, 0.4}));  // in the open room
  EXPECT_FALSE(world.enclosed({1.0, 3.0, 0.6}));  // between two boards of the (box) shelf
  const auto top = world.castDown({2.0, 0.5, 1.0});
  ASSERT_TRUE(top);
  EXPECT_EQ(top->owner, "sideboard");
  EXPECT_NEAR(top->point_W.z(), 0.85, 1e-3);
  EXPECT_GT(top->normal_W.z(), 0.99);
}

TEST(DropWorld, TheSameDropGivesTheSameRestPose) {
  World w;
  DropWorld a(w.shapes, {}), b(w.shapes, {});
  const PlacedObject start = at("tall", {2.1, 1.9, 0.82}, 0.15);
  const Landing la = a.drop(start), lb = b.drop(start), again = a.drop(start);
  EXPECT_EQ(la.steps, lb.steps);
  EXPECT_EQ(la.object.X_WO.matrix(), lb.object.X_WO.matrix());
  EXPECT_EQ(la.object.X_WO.matrix(), again.object.X_WO.matrix());
}

}  // namespace
}  // namespace asr::sim
