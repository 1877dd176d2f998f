#include "core/asr/detection_filter.h"

#include <gtest/gtest.h>

#include "core/geometry/pose.h"
#include "core/scenario/scenario_catalogue.h"

namespace asr {
namespace {

// One type of box 0.2 m tall, so a detection's centre is 0.1 m above its pose.
Scenario oneBox() {
  Scenario s;
  ObjectType box;
  box.name = "box";
  box.size = {0.1, 0.1, 0.2};
  s.object_types.push_back(box);
  Constellation c;
  c.objects.push_back({"box", "1", Pose3::Identity()});
  s.constellations.push_back(c);
  return s;
}

TEST(DetectionFilter, KeepsWhatEitherCameraSeesAndRejectsTheRest) {
  const Scenario s = oneBox();
  const IdentityCatalogue catalogue = catalogueOf(s);
  const ObjectId box = *catalogue.findObject("box", "1");
  // Both cameras look along world +x (the camera convention's view axis); the right one 0.15 m
  // to the right (-y). fovx 30 deg: at 1 m depth a camera sees |y| <= tan 15 deg = 0.268 m.
  CameraPoses cameras;
  cameras.X_WL = Pose3::Identity();
  cameras.X_WRc = makePose({0, -0.15, 0}, Eigen::Quaterniond::Identity());
  FrustumParams frustum;
  frustum.fovx = 30.0 * M_PI / 180;
  frustum.fovy = 20.0 * M_PI / 180;
  frustum.ncp = 0.4;
  frustum.fcp = 1.5;
  const auto at = [&](double x, double y) {
    return Detection{box, makePose({x, y, -0.1}, Eigen::Quaterniond::Identity())};
  };
  const std::vector<Detection> detections{
      at(1.0, 0.0),    // in both
      at(1.0, 0.26),   // in the left camera only (0.41 m off the right one's axis)
      at(1.0, -0.40),  // in the right camera only
      at(-1.0, 0.0),   // behind
      at(0.3, 0.0),    // nearer than ncp
      at(1.6, 0.0),    // beyond fcp
      at(1.0, 0.5)};   // beside both
  const FilteredDetections f = keepInViewPair(detections, cameras, frustum, catalogue);
  ASSERT_EQ(f.kept.size(), 3u);
  EXPECT_DOUBLE_EQ(f.kept[1].X_WO.translation().y(), 0.26);
  EXPECT_DOUBLE_EQ(f.kept[2].X_WO.translation().y(), -0.40);
  ASSERT_EQ(f.rejected.size(), 4u);
  EXPECT_DOUBLE_EQ(f.rejected[0].X_WO.translation().x(), -1.0);
  EXPECT_EQ(rejectionNote(f, catalogue),
            "; rejected box/1, box/1, box/1, box/1 outside the view pair");
  EXPECT_EQ(rejectionNote({f.kept, {}}, catalogue), "");
}

// The centre, not the pose's origin, decides: a box whose base is just below the frustum's lower
// face has its centre inside.
TEST(DetectionFilter, UsesTheBoxCentre) {
  const Scenario s = oneBox();
  const IdentityCatalogue catalogue = catalogueOf(s);
  CameraPoses cameras;
  cameras.X_WL = cameras.X_WRc = Pose3::Identity();
  FrustumParams frustum;
  frustum.fovy = 20.0 * M_PI / 180;
  // At 1 m depth the frustum reaches down to z = -tan 10 deg = -0.176 m.
  const Detection base_below{*catalogue.findObject("box", "1"),
                             makePose({1.0, 0, -0.25}, Eigen::Quaterniond::Identity())};
  EXPECT_EQ(keepInViewPair({base_below}, cameras, frustum, catalogue).kept.size(), 1u);
}

}  // namespace
}  // namespace asr
