// Detection of a `box` type: the frustum test takes the corners of its box and the occlusion
// rays its centre, wherever the box lies relative to the object's origin; and objects whose
// boxes overlap (world.objects_may_overlap) do not occlude each other.
#include <gtest/gtest.h>

#include "core/geometry/camera_convention.h"
#include "core/geometry/stereo_frustum.h"
#include "sim/detection/object_detector.h"

namespace asr::sim {
namespace {

// The cameras' pivot at (1, 2, 1) looks along +x (30 x 20 deg, 0.4 .. 1.5 m): at 1 m depth they
// see z in [0.82, 1.18]. The type's 0.1 m box lies 0.3 m below its origin.
Scenario room() {
  Scenario s;
  s.world.room_size = Eigen::Vector3d(6, 4, 2.5);
  ObjectType t;
  t.name = "low";
  t.box =
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.05, -0.05, -0.35), Eigen::Vector3d(0.05, 0.05, -0.25));
  t.size = t.box->sizes();
  s.object_types = {t};
  return s;
}

CameraPoses cameras(const Scenario& s) {
  CameraPoses c;
  c.X_WP = lookAt({1, 2, 1}, {2, 2, 1});
  const auto [X_WL, X_WRc] = stereoCameraPoses(c.X_WP, s.robot.mount.stereo_baseline);
  c.X_WL = X_WL;
  c.X_WRc = X_WRc;
  return c;
}

Visibility seeWithOriginAt(double z) {
  const Scenario s = room();
  Constellation c;
  c.objects.push_back({"low", "1", makePlanarPose(2, 2, 0, z)});
  MeshLibrary meshes;
  const CollisionWorld world(s, c, meshes);
  const ObjectDetector detector(s, c, world, meshes);
  return detector.visibility(cameras(s), detector.objects().front());
}

TEST(ObjectBoxDetection, CornersAndCentreAreTheBoxs) {
  const Scenario s = room();
  Constellation c;
  c.objects.push_back({"low", "1", Pose3::Identity()});
  MeshLibrary meshes;
  const CollisionWorld world(s, c, meshes);
  const ObjectDetector detector(s, c, world, meshes);
  const DetectableObject& o = detector.objects().front();
  EXPECT_TRUE(o.centre_O.isApprox(Eigen::Vector3d(0, 0, -0.3)));
  for (const auto& corner : o.corners_O) EXPECT_NEAR(std::abs(corner.z() + 0.3), 0.05, 1e-12);
}

TEST(ObjectBoxDetection, TheBoxNotTheOriginMustBeInTheFrustum) {
  EXPECT_EQ(seeWithOriginAt(1.3), Visibility::Visible);         // box at 0.95 .. 1.05
  EXPECT_EQ(seeWithOriginAt(1.0), Visibility::OutsideFrustum);  // origin centred, box below
}

// A cube whose front half is inside a block standing in front of it (boxes that overlap, as
// recorded objects' boxes do): with world.objects_may_overlap the block does not occlude it.
Visibility seeCubeInsideBlock(bool objects_may_overlap) {
  Scenario s = room();
  s.world.objects_may_overlap = objects_may_overlap;
  ObjectType cube;
  cube.name = "cube";
  cube.size = Eigen::Vector3d::Constant(0.1);
  ObjectType block;
  block.name = "block";
  block.size = Eigen::Vector3d(0.36, 0.3, 0.2);
  s.object_types = {cube, block};
  Constellation c;
  c.objects.push_back({"cube", "1", makePlanarPose(2.0, 2, 0, 0.95)});   // x 1.95 .. 2.05
  c.objects.push_back({"block", "1", makePlanarPose(1.82, 2, 0, 0.9)});  // x 1.64 .. 2.00
  MeshLibrary meshes;
  const CollisionWorld world(s, c, meshes);
  const ObjectDetector detector(s, c, world, meshes);
  return detector.visibility(cameras(s), detector.objects().front());
}

TEST(ObjectBoxDetection, OverlappingObjectsDoNotOccludeEachOtherWhenAllowed) {
  EXPECT_EQ(seeCubeInsideBlock(false), Visibility::Occluded);
  EXPECT_EQ(seeCubeInsideBlock(true), Visibility::Visible);
}

}  // namespace
}  // namespace asr::sim
