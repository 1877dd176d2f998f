// updateSet(V) (paper Sec. VI-B; docs/original-system.md, NBV normal removal): only lines of poses
// in the view's frustum that point back into the view are retired; other directions stay
// searchable.
#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"
#include "core/nbv/predicted_poses.h"

namespace asr::nbv {
namespace {

class UpdateSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Lines +x, +y, -x (object frame); the object is rotated by 90 deg, so in the world they
    // are +y, -x, -y.
    mug = poses.addType({"mug", {{1, 0, 0}, {0, 2, 0}, {-1, 0, 0}}, 2.0});
    plate = poses.addType({"plate", {{0, 1, 0}}, 3.0});
    poses.addPose(mug, "a", makePlanarPose(0, 0, kPi / 2, 1.0));
    poses.addPose(plate, "b", makePlanarPose(0, 0.05, 0, 1.0));
    poses.addPose(mug, "a", makePlanarPose(5, 5, 0, 1.0));  // far away
  }
  // A pivot at (0, 1, 1) looking along -y at the poses near the origin.
  Pose3 view() const { return lookAt({0, 1, 1}, {0, 0, 1}); }
  PredictedPoses poses;
  NbvParameters params;
  int mug = 0, plate = 0;
};

TEST_F(UpdateSetTest, LinesAreRotatedIntoTheWorldAndNormalised) {
  const auto& p = poses.poses()[0];
  EXPECT_TRUE(p.lines_W[0].isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(p.lines_W[1].isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
  EXPECT_EQ(p.activeCount(), 3);
}

TEST_F(UpdateSetTest, DeactivatesOnlyLinesPointingIntoTheView) {
  const UpdateReport r = poses.updateSet(view(), {}, params);
  // Mug near the origin: +y points at the camera (retired); -x and -y stay. Plate: +y retired.
  EXPECT_EQ(r.deactivated, 2);
  EXPECT_EQ(poses.poses()[0].active, (std::vector<std::uint8_t>{0, 1, 1}));
  EXPECT_EQ(poses.poses()[1].active, (std::vector<std::uint8_t>{0}));
  EXPECT_EQ(poses.poses()[2].activeCount(), 3);  // outside the frustum
  ASSERT_EQ(r.objects.size(), 2u);
  EXPECT_EQ(r.objects[0].type, "mug");
  EXPECT_EQ(r.objects[0].deactivated, 1);
  EXPECT_EQ(r.objects[0].active, 5);
  EXPECT_EQ(r.objects[0].total, 6);
  EXPECT_EQ(r.objects[1].type, "plate");
  EXPECT_EQ(r.objects[1].active, 0);
  EXPECT_EQ(r.active, 5);
  // A second identical update retires nothing more.
  EXPECT_EQ(poses.updateSet(view(), {}, params).deactivated, 0);
}

TEST_F(UpdateSetTest, OnlySearchedTypesAreUpdated) {
  const UpdateReport r = poses.updateSet(view(), {plate}, params);
  EXPECT_EQ(r.deactivated, 1);
  EXPECT_EQ(poses.poses()[0].activeCount(), 3);
  EXPECT_EQ(poses.poses()[1].activeCount(), 0);
}

TEST_F(UpdateSetTest, ThresholdBoundsTheRetiredCone) {
  // Seen 50 deg off the +y line: outside the 45 deg default, inside 60 deg.
  const double a = degToRad(50);
  const Eigen::Vector3d eye(std::sin(a) * 1.0, std::cos(a) * 1.0, 1.0);
  const Pose3 X = lookAt(eye, {0, 0, 1});
  EXPECT_EQ(poses.updateSet(X, {plate}, params).deactivated, 0);
  params.update_angle_threshold = degToRad(60);
  EXPECT_EQ(poses.updateSet(X, {plate}, params).deactivated, 1);
}

TEST_F(UpdateSetTest, RejectsBadInput) {
  EXPECT_THROW(poses.addType({"mug", {}, 1.0}), std::invalid_argument);
  EXPECT_THROW(poses.addType({"cup", {{0, 0, 0}}, 1.0}), std::invalid_argument);
  EXPECT_THROW(poses.addType({"cup", {}, 0.0}), std::invalid_argument);
  EXPECT_THROW(poses.addPose(7, "x", Pose3::Identity()), std::invalid_argument);
  EXPECT_THROW(poses.setActive(0, 9, true), std::out_of_range);
}

}  // namespace
}  // namespace asr::nbv
