// Predictions of `box` types (origin inside the object, -y up as the original's) placed on
// support surfaces by their box's lowest point, not by their origin.
#include <gtest/gtest.h>

#include "core/asr/support_placement.h"

namespace asr {
namespace {

TEST(SupportPlacementBox, ABoxTypeStandsByItsLowestPoint) {
  const std::vector<SupportSurface> table{
      {"table", makePlanarPose(3.0, 3.0, 0, 0.75), Eigen::Vector2d(2.0, 0.8)}};
  OccupancyGrid floor(Eigen::Vector2d::Zero(), 0.05, 120, 100, CellState::Free);
  floor.fillBox({2.0, 2.6}, {4.0, 3.4}, CellState::Occupied);
  // -y up: the box's +y face, 3.6 cm from the origin, is the base
  Pose3 X_WO = Pose3::Identity();
  X_WO.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(3.3, 3.1, 0.9);
  const Eigen::AlignedBox3d cup(Eigen::Vector3d(-0.04, -0.055, -0.04),
                                Eigen::Vector3d(0.04, 0.036, 0.04));
  std::vector<Prediction> poses{{ObjectId{0}, X_WO}};
  auto with_box = poses;
  placeOnSupport(with_box, table, floor, 0.3, 0.05,
                 [&](const Prediction&) { return std::optional(cup); });
  EXPECT_NEAR(with_box[0].X_WO.translation().z(), 0.786, 1e-9);  // base on 0.75
  EXPECT_NEAR(with_box[0].X_WO.translation().x(), 3.3, 1e-9);
  // without the box, the origin is taken for the base
  placeOnSupport(poses, table, floor, 0.3);
  EXPECT_NEAR(poses[0].X_WO.translation().z(), 0.75, 1e-9);
}

}  // namespace
}  // namespace asr
