// The detection truth table (docs/simulator.md, "Detection"): inside / outside each frustum, too
// near, too far, occluded, seen from the back, for each stereo mode.
#include "sim/detection/object_detector.h"

#include <gtest/gtest.h>

#include "core/geometry/camera_convention.h"
#include "core/geometry/stereo_frustum.h"

namespace asr::sim {
namespace {

// A 6 m x 4 m room; the cameras' pivot at (1, 2, 1) looks along +x (baseline 0.153 m, 30 x 20
// deg, 0.4 .. 1.5 m). The "front" type is a 0.1 m cube seen only from its +x side; "any" is the
// same cube without lines of sight.
Scenario room() {
  Scenario s;
  s.world.room_size = Eigen::Vector3d(6, 4, 2.5);
  ObjectType front;
  front.name = "front";
  front.lines_of_sight = {Eigen::Vector3d::UnitX()};
  ObjectType any;
  any.name = "any";
  s.object_types = {front, any};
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

// One cube whose centre is at (x, y, 1), facing the cameras (yaw pi turns its +x to -x) plus
// `yaw_offset`.
Constellation cubeAt(const std::string& type, double x, double y, double yaw_offset = 0) {
  Constellation c;
  c.objects.push_back({type, "1", makePlanarPose(x, y, M_PI + yaw_offset, 0.95)});
  return c;
}

Furniture wallPiece(double x, double y, double width) {
  Furniture f;
  f.name = "panel";
  f.kind = FurnitureKind::Box;
  f.X_WF = makePlanarPose(x, y, 0);
  f.size = Eigen::Vector3d(0.05, width, 1.3);
  return f;
}

Visibility see(const Scenario& s, const Constellation& c, StereoMode mode = StereoMode::Both) {
  Scenario with_mode = s;
  with_mode.simulation.detection.frustum_mode = mode;
  MeshLibrary meshes;
  const CollisionWorld world(with_mode, c, meshes);
  const ObjectDetector detector(with_mode, c, world, meshes);
  return detector.visibility(cameras(with_mode), detector.objects().front());
}

TEST(ObjectDetector, SeesAFacingCubeInTheMiddleOfBothFrustums) {
  for (const StereoMode m :
       {StereoMode::Both, StereoMode::Either, StereoMode::Left, StereoMode::Right})
    EXPECT_EQ(see(room(), cubeAt("front", 2.0, 2.0), m), Visibility::Visible) << toString(m);
}

TEST(ObjectDetector, InsideTheLeftFrustumOnlyDependsOnTheMode) {
  // At 1 m the left camera covers y - 2 in [-0.19, 0.34], the right one [-0.34, 0.19].
  const Constellation left_only = cubeAt("front", 2.0, 2.27);
  EXPECT_EQ(see(room(), left_only, StereoMode::Both), Visibility::OutsideFrustum);
  EXPECT_EQ(see(room(), left_only, StereoMode::Either), Visibility::Visible);
  EXPECT_EQ(see(room(), left_only, StereoMode::Left), Visibility::Visible);
  EXPECT_EQ(see(room(), left_only, StereoMode::Right), Visibility::OutsideFrustum);
  const Constellation right_only = cubeAt("front", 2.0, 1.73);
  EXPECT_EQ(see(room(), right_only, StereoMode::Both), Visibility::OutsideFrustum);
  EXPECT_EQ(see(room(), right_only, StereoMode::Either), Visibility::Visible);
  EXPECT_EQ(see(room(), right_only, StereoMode::Left), Visibility::OutsideFrustum);
  EXPECT_EQ(see(room(), right_only, StereoMode::Right), Visibility::Visible);
}

TEST(ObjectDetector, OutsideBothFrustumsIsNotSeenInAnyMode) {
  for (const StereoMode m :
       {StereoMode::Both, StereoMode::Either, StereoMode::Left, StereoMode::Right})
    EXPECT_EQ(see(room(), cubeAt("front", 2.0, 2.6), m), Visibility::OutsideFrustum);
  // Half out of the frustum: all eight corners must be inside.
  EXPECT_EQ(see(room(), cubeAt("front", 2.0, 2.33)), Visibility::OutsideFrustum);
}

// The partial-visibility option: a cube straddling the right camera's edge (y - 2 in [0.14, 0.24]
// against the edge at 0.19) has 4 of its 8 corners in that frustum and all in the left one.
TEST(ObjectDetector, MinInsideFractionLetsAPartlyVisibleObjectBeSeen) {
  const Constellation straddling = cubeAt("front", 2.0, 2.19);
  Scenario s = room();
  EXPECT_EQ(see(s, straddling), Visibility::Visible);  // the default, 0.5: four corners
  s.simulation.detection.min_inside_fraction = 1;      // the original's rule: every corner
  EXPECT_EQ(see(s, straddling), Visibility::OutsideFrustum);
  s.simulation.detection.min_inside_fraction = 0.5;
  EXPECT_EQ(see(s, straddling), Visibility::Visible);
  s.simulation.detection.min_inside_fraction = 0.6;  // 4.8 corners: 5 needed
  EXPECT_EQ(see(s, straddling), Visibility::OutsideFrustum);
  s.simulation.detection.min_inside_fraction = 0.5;  // wholly outside stays unseen
  EXPECT_EQ(see(s, cubeAt("front", 2.0, 2.6)), Visibility::OutsideFrustum);
}

// The original's whole-box rule (min_inside_fraction 1) tells near, far and aside apart; the
// default (half the corners) sees a cube that straddles a clipping plane.
TEST(ObjectDetector, TooNearAndTooFar) {
  Scenario whole = room();
  whole.simulation.detection.min_inside_fraction = 1;
  EXPECT_EQ(see(whole, cubeAt("front", 1.3, 2.0)), Visibility::TooNear);   // 0.25 .. 0.35 m
  EXPECT_EQ(see(whole, cubeAt("front", 1.43, 2.0)), Visibility::TooNear);  // straddles ncp
  EXPECT_EQ(see(whole, cubeAt("front", 1.6, 2.0)), Visibility::Visible);   // 0.55 .. 0.65 m
  // At 0.45 m the frustum is only 0.24 m wide: the cube's outer corners stick out sideways.
  EXPECT_EQ(see(whole, cubeAt("front", 1.5, 2.0)), Visibility::OutsideFrustum);
  EXPECT_EQ(see(whole, cubeAt("front", 2.4, 2.0)), Visibility::Visible);  // 1.35 .. 1.45 m
  EXPECT_EQ(see(whole, cubeAt("front", 2.5, 2.0)), Visibility::TooFar);   // straddles fcp
  EXPECT_EQ(see(whole, cubeAt("front", 2.7, 2.0)), Visibility::TooFar);
  EXPECT_EQ(see(room(), cubeAt("front", 1.3, 2.0)), Visibility::TooNear);  // wholly too near
  EXPECT_EQ(see(room(), cubeAt("front", 2.5, 2.0)), Visibility::Visible);  // half before fcp
  EXPECT_EQ(see(room(), cubeAt("front", 2.7, 2.0)), Visibility::TooFar);   // wholly too far
}

TEST(ObjectDetector, ABoxInTheLineOfSightOccludes) {
  Scenario s = room();
  s.world.furniture.push_back(wallPiece(1.6, 2.0, 0.5));
  EXPECT_EQ(see(s, cubeAt("front", 2.0, 2.0)), Visibility::Occluded);
  EXPECT_EQ(see(s, cubeAt("any", 2.0, 2.0), StereoMode::Either), Visibility::Occluded);
  // Behind the cube instead: nothing in the way.
  s.world.furniture.back() = wallPiece(2.3, 2.0, 0.5);
  EXPECT_EQ(see(s, cubeAt("front", 2.0, 2.0)), Visibility::Visible);
}

TEST(ObjectDetector, ANarrowPostHidesTooFewPointsToOcclude) {
  Scenario s = room();
  s.world.furniture.push_back(wallPiece(1.9, 2.0, 0.02));  // a 2 cm post before the centre
  EXPECT_EQ(see(s, cubeAt("front", 2.0, 2.0)), Visibility::Visible);
  s.simulation.detection.min_visible_fraction = 1.0;  // every test point must be reached
  EXPECT_EQ(see(s, cubeAt("front", 2.0, 2.0)), Visibility::Occluded);
}

TEST(ObjectDetector, SeenFromTheBackOrTheSideIsUnfavourable) {
  EXPECT_EQ(see(room(), cubeAt("front", 2.0, 2.0, M_PI)), Visibility::Unfavourable);
  EXPECT_EQ(see(room(), cubeAt("front", 2.0, 2.0, M_PI / 2)), Visibility::Unfavourable);
  // Within the favourable angle (63.43 deg by default) and beyond it.
  EXPECT_EQ(see(room(), cubeAt("front", 2.0, 2.0, 1.0)), Visibility::Visible);       // 57 deg
  EXPECT_EQ(see(room(), cubeAt("front", 2.0, 2.0, 1.2)), Visibility::Unfavourable);  // 69 deg
  Scenario strict = room();
  strict.simulation.detection.favourable_angle_rad = 0.5;
  EXPECT_EQ(see(strict, cubeAt("front", 2.0, 2.0, 0.6)), Visibility::Unfavourable);
  // A type without lines of sight is seen from everywhere.
  EXPECT_EQ(see(room(), cubeAt("any", 2.0, 2.0, M_PI)), Visibility::Visible);
}

TEST(ObjectDetector, VisibleObjectsListsOnlyTheRequestedTypes) {
  const Scenario s = room();
  Constellation c = cubeAt("front", 2.0, 2.0);
  c.objects.push_back({"any", "7", makePlanarPose(2.2, 2.15, 0, 0.95)});
  c.objects.push_back({"any", "8", makePlanarPose(2.2, 2.6, 0, 0.95)});  // outside
  MeshLibrary meshes;
  const CollisionWorld world(s, c, meshes);
  const ObjectDetector detector(s, c, world, meshes);
  EXPECT_EQ(detector.visibleObjects(cameras(s), {"any"}), (std::vector<std::size_t>{1}));
  EXPECT_EQ(detector.visibleObjects(cameras(s), {"front", "any"}),
            (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(detector.visibleObjects(cameras(s), {}).empty());
}

TEST(ObjectDetector, MeshObjectsAreTestedWithPointsSpreadOverTheMesh) {
  Scenario s = room();
  s.object_types[1].mesh_path = std::string(ASR_SOURCE_DIR) + "/assets/objects/cup.obj";
  s.simulation.detection.occlusion_points = 12;
  Constellation c;
  c.objects.push_back({"any", "1", makePlanarPose(2.0, 2.0, 0, 0.95)});
  MeshLibrary meshes;
  const CollisionWorld world(s, c, meshes);
  const ObjectDetector detector(s, c, world, meshes);
  const DetectableObject& cup = detector.objects().front();
  ASSERT_EQ(cup.samples_O.size(), 12u);
  const TriangleMesh& mesh = meshes.get(s.object_types[1].mesh_path);
  for (const auto& p : cup.samples_O) {  // inside the mesh's bounds
    EXPECT_TRUE((p.array() >= mesh.minCorner().cast<double>().array() - 1e-9).all());
    EXPECT_TRUE((p.array() <= mesh.maxCorner().cast<double>().array() + 1e-9).all());
  }
  EXPECT_EQ(detector.visibility(cameras(s), cup), Visibility::Visible);
  s.world.furniture.push_back(wallPiece(1.6, 2.0, 0.5));
  const CollisionWorld blocked(s, c, meshes);
  const ObjectDetector behind(s, c, blocked, meshes);
  EXPECT_EQ(behind.visibility(cameras(s), behind.objects().front()), Visibility::Occluded);
}

}  // namespace
}  // namespace asr::sim
