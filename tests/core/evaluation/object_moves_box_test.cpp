// The placement rules of the emplacement families for `box` types (objects whose origin is not
// at their base, -y up as the original's): they stand on a surface by their box's lowest point,
// their footprint is the box's face across the axis nearest to the vertical, and their heights
// are their box's.
#include <gtest/gtest.h>

#include "core/evaluation/object_moves.h"

namespace asr::evaluation {
namespace {

// -y up (Rx(-90 deg) turns y to world -z): the box's +y face (5 cm below the origin) is the base.
// The box is 0.2 m wide (x), 0.2 m tall (y) and 4 cm deep (z, world y once upright).
ObjectType tallBox() {
  ObjectType t;
  t.name = "tall";
  t.box =
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.1, -0.15, -0.02), Eigen::Vector3d(0.1, 0.05, 0.02));
  t.size = t.box->sizes();
  return t;
}

PlacedObject upright(double x, double y, double z) {
  Pose3 X_WO = Pose3::Identity();
  X_WO.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(x, y, z);
  return {"tall", "1", X_WO};
}

// A 1 m x 0.6 m surface at 0.75 m centred on (0, 0).
const std::vector<SupportSurface> kTable{
    {"table", makePlanarPose(0, 0, 0, 0.75), Eigen::Vector2d(1.0, 0.6)}};

TEST(ObjectMovesBox, StandsOnItsBoxsLowestPoint) {
  const PlacedObject o = upright(0.2, 0.1, 0.80);  // origin 5 cm above its base at 0.75
  EXPECT_EQ(standingSurface(kTable, tallBox(), o), std::optional<int>(0));
  EXPECT_FALSE(standingSurface(kTable, o));  // by its origin it would float
  EXPECT_FALSE(standingSurface(kTable, tallBox(), upright(0.2, 0.1, 0.85)));
}

TEST(ObjectMovesBox, FootprintIsTheBoxAcrossTheVertical) {
  // 3 cm from the table's +y edge: the upright box reaches 2 cm along world y, so it stays on.
  EXPECT_TRUE(footprintOnSurface(kTable[0], tallBox(), upright(0.2, 0.27, 0.80)));
  EXPECT_FALSE(footprintOnSurface(kTable[0], tallBox(), upright(0.2, 0.29, 0.80)));
  EXPECT_FALSE(footprintOnSurface(kTable[0], tallBox(), upright(0.42, 0.0, 0.80)));  // x: 0.1
}

TEST(ObjectMovesBox, OverlapUsesTheBoxsHeights) {
  const ObjectType t = tallBox();
  const PlacedObject a = upright(0, 0, 0.80);  // box from 0.75 to 0.95
  EXPECT_TRUE(objectsOverlap(t, a, t, upright(0.1, 0, 0.80)));
  EXPECT_TRUE(objectsOverlap(t, a, t, upright(0, 0, 0.95)));      // 0.90 .. 1.10
  EXPECT_FALSE(objectsOverlap(t, a, t, upright(0, 0, 1.01)));     // 0.96 .. 1.16: above it
  EXPECT_FALSE(objectsOverlap(t, a, t, upright(0, 0.05, 0.80)));  // beside it along world y
}

}  // namespace
}  // namespace asr::evaluation
