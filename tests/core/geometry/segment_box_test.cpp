#include "core/geometry/segment_box.h"

#include <gtest/gtest.h>

#include "core/geometry/angles.h"

namespace asr {
namespace {

// A 1 x 0.5 x 0.2 box centred at (2, 0, 0.5), turned 90 deg about z (so 0.5 along x, 1 along y).
OrientedBox turnedBox() {
  return {makePlanarPose(2.0, 0.0, kPi / 2, 0.5), Eigen::Vector3d(1.0, 0.5, 0.2)};
}

TEST(SegmentIntersectsBox, CrossingTheBoxHits) {
  EXPECT_TRUE(segmentIntersectsBox({0, 0, 0.5}, {4, 0, 0.5}, turnedBox()));
  EXPECT_TRUE(segmentIntersectsBox({2, -2, 0.5}, {2, 2, 0.5}, turnedBox()));
  EXPECT_TRUE(segmentIntersectsBox({0, 0.4, 0.5}, {4, 0.4, 0.5}, turnedBox()));  // within 0.5 of y
}

TEST(SegmentIntersectsBox, PassingBesideAboveOrShortOfItMisses) {
  EXPECT_FALSE(segmentIntersectsBox({0, 0.6, 0.5}, {4, 0.6, 0.5}, turnedBox()));  // beside
  EXPECT_FALSE(segmentIntersectsBox({0, 0, 0.7}, {4, 0, 0.7}, turnedBox()));      // above
  EXPECT_FALSE(segmentIntersectsBox({0, 0, 0.5}, {1.7, 0, 0.5}, turnedBox()));    // stops short
  EXPECT_FALSE(segmentIntersectsBox({0, 0, 1.5}, {4, 0, 0.605}, turnedBox()));  // descends too late
}

TEST(SegmentIntersectsBox, EndpointsInsideOrOnTheSurfaceHit) {
  EXPECT_TRUE(segmentIntersectsBox({2, 0, 0.5}, {5, 5, 5}, turnedBox()));
  EXPECT_TRUE(segmentIntersectsBox({0, 0, 0.5}, {1.75, 0, 0.5}, turnedBox()));  // touches the face
  EXPECT_TRUE(segmentIntersectsBox({2, 0, 0.5}, {2, 0, 0.5}, turnedBox()));     // a point inside
  EXPECT_FALSE(segmentIntersectsBox({0, 0, 0.5}, {0, 0, 0.5}, turnedBox()));    // a point outside
}

}  // namespace
}  // namespace asr
