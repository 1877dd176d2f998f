// Predicted poses placed where objects can stand: onto the surface under them, from free floor
// onto a surface nearby, dropped over empty floor far from any surface or outside the map, and
// left alone over furniture core has no surface for.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/asr/support_placement.h"
#include "core/geometry/angles.h"

namespace asr {
namespace {

// A 6 m x 5 m map, free but for a table (x 2-4, y 2.6-3.4, top 0.75 m), a shelf (x 5-5.4,
// y 1-2, boards 0.5 and 1.0, top 1.6) and a block of mesh furniture at x 1-1.5, y 4-4.5.
struct Room {
  std::vector<SupportSurface> surfaces;
  OccupancyGrid floor{Eigen::Vector2d::Zero(), 0.05, 120, 100, CellState::Free};
  Room() {
    surfaces.push_back({"table", makePlanarPose(3.0, 3.0, 0, 0.75), {2.0, 0.8}});
    for (double z : {0.5, 1.0, 1.6})
      surfaces.push_back({"shelf", makePlanarPose(5.2, 1.5, 0, z), {0.4, 1.0}});
    floor.fillBox({2.0, 2.6}, {4.0, 3.4}, CellState::Occupied);
    floor.fillBox({5.0, 1.0}, {5.4, 2.0}, CellState::Occupied);
    floor.fillBox({1.0, 4.0}, {1.5, 4.5}, CellState::Occupied);
  }
};

std::vector<Prediction> at(double x, double y, double z, double yaw = 0) {
  return {Prediction{ObjectId{0}, makePlanarPose(x, y, yaw, z)}};
}

TEST(SupportPlacement, AFloatingOrSunkenPoseGoesOntoTheSurfaceUnderIt) {
  const Room room;
  for (const double z : {0.95, 0.6}) {
    auto poses = at(3.3, 3.1, z, degToRad(30));
    const SupportPlacement r = placeOnSupport(poses, room.surfaces, room.floor, 0.3);
    ASSERT_EQ(poses.size(), 1u);
    EXPECT_EQ(r.lifted, 1);
    EXPECT_TRUE(poses[0].X_WO.translation().isApprox(Eigen::Vector3d(3.3, 3.1, 0.75)));
    EXPECT_TRUE(poses[0].X_WO.linear().isApprox(makePlanarPose(0, 0, degToRad(30)).linear()));
  }
  auto on = at(3.3, 3.1, 0.75);
  EXPECT_EQ(placeOnSupport(on, room.surfaces, room.floor, 0.3).lifted, 0);  // already there
}

TEST(SupportPlacement, InAShelfTheBoardNearestInHeight) {
  const Room room;
  auto poses = at(5.2, 1.4, 1.12);
  placeOnSupport(poses, room.surfaces, room.floor, 0.3);
  EXPECT_NEAR(poses[0].X_WO.translation().z(), 1.0, 1e-12);
  poses = at(5.2, 1.4, 1.4);
  placeOnSupport(poses, room.surfaces, room.floor, 0.3);
  EXPECT_NEAR(poses[0].X_WO.translation().z(), 1.6, 1e-12);
}

TEST(SupportPlacement, OverFreeFloorNearATableOntoItsEdgeFarAwayDropped) {
  const Room room;
  std::vector<Prediction> poses = at(3.5, 3.6, 0.8);  // 0.2 m beyond the table's +y edge
  const auto far = at(3.5, 4.2, 0.8);                 // 0.8 m beyond it
  poses.insert(poses.end(), far.begin(), far.end());
  const SupportPlacement r = placeOnSupport(poses, room.surfaces, room.floor, 0.3);
  EXPECT_EQ(r.shifted, 1);
  EXPECT_EQ(r.dropped, 1);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_TRUE(poses[0].X_WO.translation().isApprox(Eigen::Vector3d(3.5, 3.35, 0.75)))
      << "5 cm inside the edge: " << poses[0].X_WO.translation().transpose();
}

TEST(SupportPlacement, OverUnknownFurnitureKeptOutsideTheMapDropped) {
  const Room room;
  auto poses = at(1.2, 4.2, 0.9);  // the mesh block: core knows no top for it
  const Pose3 before = poses[0].X_WO;
  EXPECT_EQ(placeOnSupport(poses, room.surfaces, room.floor, 0.3).dropped, 0);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_TRUE(poses[0].X_WO.isApprox(before));
  poses = at(7.0, 3.0, 0.75);
  EXPECT_EQ(placeOnSupport(poses, room.surfaces, room.floor, 0.3).dropped, 1);
  EXPECT_TRUE(poses.empty());
}

TEST(SupportPlacement, BadDistancesThrow) {
  const Room room;
  auto poses = at(3, 3, 0.75);
  EXPECT_THROW(placeOnSupport(poses, room.surfaces, room.floor, -1), std::invalid_argument);
  EXPECT_THROW(placeOnSupport(poses, room.surfaces, room.floor, 0.3, NAN), std::invalid_argument);
}

}  // namespace
}  // namespace asr
