// Repeated detections merged into an object's estimate within 2 cm and 0.1 rad, a running mean;
// detections beyond either left out; another object's refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include <Eigen/Geometry>

#include "core/episode/detection_merge.h"
#include "core/geometry/angles.h"

namespace asr {
namespace {

Detection at(int object, double x, double yaw) {
  return {ObjectId{object}, makePlanarPose(x, 1.0, yaw, 0.75)};
}

TEST(DetectionMerge, CloseDetectionsAverageIntoTheEstimate) {
  ObjectEstimate e{at(3, 2.00, 0.0), 1};
  EXPECT_TRUE(mergeDetection(e, at(3, 2.01, 0.06)));
  EXPECT_EQ(e.detections, 2);
  EXPECT_NEAR(e.estimate.X_WO.translation().x(), 2.005, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(e.estimate.X_WO.linear()).angle(), 0.03, 1e-9);
  // A third one weighs a third: the mean of all three positions.
  EXPECT_TRUE(mergeDetection(e, at(3, 2.02, 0.03)));
  EXPECT_EQ(e.detections, 3);
  EXPECT_NEAR(e.estimate.X_WO.translation().x(), 2.01, 1e-12);
  EXPECT_NEAR(e.estimate.X_WO.translation().z(), 0.75, 1e-12);
}

TEST(DetectionMerge, DetectionsBeyondTheClusterLeaveTheEstimate) {
  ObjectEstimate e{at(3, 2.00, 0.0), 1};
  const Pose3 before = e.estimate.X_WO;
  EXPECT_FALSE(mergeDetection(e, at(3, 2.03, 0.0)));   // 3 cm away
  EXPECT_FALSE(mergeDetection(e, at(3, 2.00, 0.15)));  // turned by 0.15 rad
  EXPECT_EQ(e.detections, 1);
  EXPECT_TRUE(e.estimate.X_WO.isApprox(before));
}

TEST(DetectionMerge, AnotherObjectIsRefused) {
  ObjectEstimate e{at(3, 2.00, 0.0), 1};
  EXPECT_THROW(mergeDetection(e, at(4, 2.00, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace asr
