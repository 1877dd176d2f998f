// Types given by a `box` (corners in the object frame) instead of a `size`: the prediction cloud
// places the rated point and the detection filter its test point at the box's centre, wherever
// the box lies relative to the object's origin.
#include <gtest/gtest.h>

#include "core/asr/detection_filter.h"
#include "core/asr/prediction_cloud.h"
#include "core/geometry/pose.h"
#include "core/scenario/scenario_catalogue.h"

namespace asr {
namespace {

// One type whose box hangs below and beside its origin, as the original's objects do (their
// origin inside them, their -y up): centre (0.1, -0.05, -0.3) in the object frame.
Scenario offsetBox() {
  Scenario s;
  ObjectType t;
  t.name = "a";
  t.lines_of_sight = {{1, 0, 0}};
  t.box = Eigen::AlignedBox3d(Eigen::Vector3d(0.0, -0.1, -0.4), Eigen::Vector3d(0.2, 0.0, -0.2));
  t.size = t.box->sizes();
  s.object_types = {t};
  Constellation c;
  c.objects = {{"a", "1", Pose3::Identity()}};
  s.constellations = {c};
  return s;
}

TEST(ObjectTypeBox, SizeStandsOnTheOriginAndBoxIsAsGiven) {
  ObjectType sized;
  sized.size = Eigen::Vector3d(0.2, 0.4, 0.6);
  EXPECT_TRUE(sized.boxO().min().isApprox(Eigen::Vector3d(-0.1, -0.2, 0.0)));
  EXPECT_TRUE(sized.boxO().max().isApprox(Eigen::Vector3d(0.1, 0.2, 0.6)));
  const ObjectType boxed = offsetBox().object_types[0];
  EXPECT_TRUE(boxed.boxO().center().isApprox(Eigen::Vector3d(0.1, -0.05, -0.3)));
  EXPECT_TRUE(boxed.boxO().sizes().isApprox(Eigen::Vector3d(0.2, 0.1, 0.2)));
}

TEST(ObjectTypeBox, PredictionCloudPlacesTheRatedPointAtTheBoxCentre) {
  const Scenario s = offsetBox();
  ism::SceneModelSet models;
  models.type_names = {"a"};
  models.instance_ids = {"1"};
  const IdentityCatalogue catalogue = catalogueOf(s, models);
  // The object turned by 90 deg about z at (1, 2, 3): the centre's x offset points along +y.
  const Pose3 X_WO = makePlanarPose(1, 2, M_PI / 2, 3);
  const auto cloud = makePredictionCloud(predictionsOf({{0, 0, X_WO}}, catalogue), catalogue, {});
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_TRUE(cloud.poses()[0].X_WB.translation().isApprox(Eigen::Vector3d(1.05, 2.1, 2.7)))
      << cloud.poses()[0].X_WB.translation().transpose();
}

TEST(ObjectTypeBox, DetectionFilterTestsTheBoxCentre) {
  const Scenario s = offsetBox();
  const IdentityCatalogue catalogue = catalogueOf(s);
  CameraPoses cameras;
  cameras.X_WL = cameras.X_WRc = Pose3::Identity();
  FrustumParams frustum;
  frustum.fovy = 20.0 * M_PI / 180;
  // At 1 m depth the frustum spans z in [-0.176, 0.176]: an origin at z = 0.35 is above it, the
  // box's centre (0.3 below the origin) inside; an origin at z = 0 has its centre below.
  const ObjectId a = *catalogue.findObject("a", "1");
  const Detection origin_above{a, makePose({0.9, 0, 0.35}, Eigen::Quaterniond::Identity())};
  const Detection origin_inside{a, makePose({0.9, 0, 0.0}, Eigen::Quaterniond::Identity())};
  const auto f = keepInViewPair({origin_above, origin_inside}, cameras, frustum, catalogue);
  ASSERT_EQ(f.kept.size(), 1u);
  EXPECT_DOUBLE_EQ(f.kept[0].X_WO.translation().z(), 0.35);
}

}  // namespace
}  // namespace asr
