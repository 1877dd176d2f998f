// Each NBV formula against hand-computed values (paper Sec. VI-C, Algo. 3; docs/original-system.md,
// NBV utility to NBV rating).
#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/nbv/inverse_cost.h"
#include "core/nbv/nbv_parameters.h"
#include "core/nbv/raised_cosine.h"
#include "core/nbv/utility.h"
#include "tests/core/common/error_keys.h"

namespace asr::nbv {
namespace {

TEST(RaisedCosine, EndpointsAndMidpoint) {
  EXPECT_DOUBLE_EQ(raisedCosine(0.0, 2.0), 1.0);
  EXPECT_NEAR(raisedCosine(1.0, 2.0), 0.5, 1e-15);  // 1/2 + 1/2 cos(pi/2)
  EXPECT_NEAR(raisedCosine(0.5, 2.0), 0.5 + 0.5 * std::sqrt(0.5), 1e-15);
  EXPECT_EQ(raisedCosine(2.0, 2.0), 0.0);
  EXPECT_EQ(raisedCosine(3.0, 2.0), 0.0);
}

TEST(Utility, SideUtilityIsOneOnAxisAndHalfAtHalfTheCone) {
  FrustumParams f;  // 30 x 20 deg: cone half-angle 10 deg
  const Eigen::Vector3d cam(0, 0, 0), axis(1, 0, 0);
  EXPECT_DOUBLE_EQ(sideUtility(cam, axis, {1, 0, 0}, f), 1.0);
  const double a = degToRad(5.0);
  EXPECT_NEAR(sideUtility(cam, axis, {std::cos(a), std::sin(a), 0}, f), 0.5, 1e-12);
  const double b = degToRad(10.5);
  EXPECT_EQ(sideUtility(cam, axis, {std::cos(b), 0, std::sin(b)}, f), 0.0);
}

TEST(Utility, ProximityUtilityPeaksHalfWayBetweenTheClippingPlanes) {
  FrustumParams f;  // 0.4 .. 1.5: middle 0.95, half-width 0.55
  const Eigen::Vector3d cam(0, 0, 0), axis(1, 0, 0);
  EXPECT_DOUBLE_EQ(proximityUtility(cam, axis, {0.95, 0.1, 0}, f), 1.0);
  EXPECT_NEAR(proximityUtility(cam, axis, {0.95 + 0.275, 0, 0}, f), 0.5, 1e-12);
  EXPECT_NEAR(proximityUtility(cam, axis, {0.4, 0, 0}, f), 0.0, 1e-15);
  EXPECT_EQ(proximityUtility(cam, axis, {1.6, 0, 0}, f), 0.0);
}

TEST(Utility, OrientationUtilityTakesTheBestActiveLine) {
  NbvParameters p;  // threshold 45 deg
  const Eigen::Vector3d cam(0, 0, 0), axis(1, 0, 0), x_p(1, 0, 0);
  // Ray from the pose to the camera is -x. Lines: 22.5 deg off (f = 0.5) and exactly -x.
  const double a = degToRad(22.5);
  std::vector<Eigen::Vector3d> lines{{-std::cos(a), std::sin(a), 0}, {-1, 0, 0}};
  EXPECT_DOUBLE_EQ(orientationUtility(cam, axis, x_p, lines, {1, 1}, p), 1.0);
  EXPECT_NEAR(orientationUtility(cam, axis, x_p, lines, {1, 0}, p), 0.5, 1e-12);
  EXPECT_EQ(orientationUtility(cam, axis, x_p, lines, {0, 0}, p), 0.0);
  EXPECT_EQ(orientationUtility(cam, axis, x_p, {}, {}, p), 1.0);
  // Ray and optical axis differ for an off-centre pose: 0.1 m sideways at 1 m.
  const Eigen::Vector3d off(1, 0.1, 0);
  const std::vector<Eigen::Vector3d> back{{-1, 0, 0}};
  const double ray_angle = std::atan2(0.1, 1.0);
  EXPECT_NEAR(orientationUtility(cam, axis, off, back, {1}, p), raisedCosine(ray_angle, kPi / 4),
              1e-12);
  p.line_reference = LineReference::OpticalAxis;
  EXPECT_DOUBLE_EQ(orientationUtility(cam, axis, off, back, {1}, p), 1.0);
}

TEST(Utility, PoseUtilityIsTheProductAndSwitchesReplaceFactorsByOne) {
  NbvParameters p;  // cone half-angle 10 deg, clipping planes 0.4 .. 1.5, line threshold 45 deg
  // 5 deg off the axis at depth 1.225: ua = f(5, 10) = 0.5; ud = f(|1.225 - 0.95|, 0.55) = 0.5;
  // the ray to the camera is 5 deg off the line: un = f(5, 45) = (1 + cos 20 deg) / 2 = 0.96985.
  const Eigen::Vector3d x_p(1.225, 1.225 * std::tan(degToRad(5.0)), 0);
  const std::vector<Eigen::Vector3d> lines{{-1, 0, 0}};
  const Eigen::Vector3d cam(0, 0, 0), axis(1, 0, 0);
  EXPECT_NEAR(poseUtility(cam, axis, x_p, lines, {1}, p), 0.242462, 1e-6);
  p.use_side_utility = false;
  EXPECT_NEAR(poseUtility(cam, axis, x_p, lines, {1}, p), 0.484923, 1e-6);
  p.use_proximity_utility = false;
  EXPECT_NEAR(poseUtility(cam, axis, x_p, lines, {1}, p), 0.969846, 1e-6);
  p.use_orientation_utility = false;
  EXPECT_EQ(poseUtility(cam, axis, x_p, lines, {1}, p), 1.0);
  EXPECT_EQ(poseUtility(cam, axis, x_p, lines, {0}, p), 0.0);  // retired lines: never searched
  p.use_side_utility = true;
  EXPECT_NEAR(poseUtility(cam, axis, x_p, lines, {1}, p), 0.5, 1e-12);
}

TEST(InverseCost, HandComputedTerms) {
  NbvParameters p;  // pan span 40 deg, tilt span 70 deg
  p.sigma_base = 2;
  RobotConfiguration from{0, 0, 0, 0, 0};
  RobotConfiguration to{2, 0, kPi / 2, degToRad(10), degToRad(-35)};
  const InverseCosts c = movementInverseCosts(from, to, p);
  EXPECT_NEAR(c.base_distance, std::exp(-4.0 / 8.0), 1e-15);
  // Drive along +x (no turn), then turn 90 deg: 1 - (pi/2) / (2 pi).
  EXPECT_NEAR(c.base_rotation, 0.75, 1e-15);
  EXPECT_NEAR(c.pan, 0.75, 1e-12);
  EXPECT_NEAR(c.tilt, 0.5, 1e-12);
  EXPECT_EQ(c.ptu_axis, PtuAxis::Tilt);  // tilt moves relatively more: it is the slower axis
  EXPECT_NEAR(c.ptu, 0.5, 1e-12);
  EXPECT_NEAR(c.weighted_movement, 135 * c.base_distance + 1 * 0.5 + 10 * 0.75, 1e-12);
  // Pure rotation.
  const InverseCosts r = movementInverseCosts(from, {0, 0, -kPi / 2, 0, 0}, p);
  EXPECT_NEAR(r.base_rotation, 0.75, 1e-15);
  EXPECT_EQ(r.base_distance, 1.0);
}

TEST(Normalization, CountsEveryWeightOnce) {
  NbvParameters p;
  EXPECT_DOUBLE_EQ(ratingNormalization(p), 60 + 135 + 1 + 10 + 10);
  EXPECT_DOUBLE_EQ(inverseCostNormalization(p), 135 + 1 + 10 + 10);
  EXPECT_NEAR(recognitionInverseCost(3, 12), 0.75, 1e-15);
}

TEST(Parameters, TakeTheHardwareFromTheRobot) {
  NbvSettings settings;
  settings.sphere_samples = 100;
  Robot robot;
  robot.ptu.pan_min = -1;
  robot.mount.stereo_baseline = 0.2;
  const NbvParameters p(settings, robot);
  EXPECT_EQ(p.sphere_samples, 100);
  EXPECT_EQ(p.ptu.pan_min, -1);
  EXPECT_EQ(p.mount.stereo_baseline, 0.2);
  EXPECT_DOUBLE_EQ(p.robot_radius, robot.radius + settings.clearance);
  EXPECT_EQ(parseAggregation("mean_times_inverse_cost"), Aggregation::MeanTimesInverseCost);
  EXPECT_THROW(parseStopRule("never"), std::invalid_argument);
}

using testing::errorKeys;

TEST(Parameters, ValidateNamesEveryBadSettingByItsKey) {
  EXPECT_TRUE(NbvSettings{}.validate().empty());
  NbvSettings s;
  s.omega_utility = 0;  // no utility term: the reward could not prefer any view
  s.hex_radius = -1;
  s.min_spacing = 2 * s.start_spacing;  // the finest step cannot be coarser than the first
  s.normal_angle_threshold = 0;
  s.threads = 0;
  const ParameterErrors errors = s.validate();
  EXPECT_EQ(errorKeys(errors),
            (std::vector<std::string>{"min_spacing", "hex_radius", "normal_angle_threshold",
                                      "omega_utility", "threads"}));
  EXPECT_EQ(errors[3].message, "must be > 0");
  EXPECT_EQ(errors[2].message, "must be in (0, 180] degrees");
}

TEST(Parameters, ValidateNamesBadHardwareByItsProblemFileKey) {
  NbvParameters q;
  EXPECT_TRUE(q.validate().empty());
  EXPECT_NO_THROW(requireValid(q));
  q.frustum.fcp = q.frustum.ncp;
  q.ptu.tilt_max = 2.0;  // beyond straight up
  q.epsilon = -1;
  EXPECT_EQ(errorKeys(q.validate()),
            (std::vector<std::string>{"nbv.epsilon", "robot.frustum.fcp", "robot.ptu.tilt_max"}));
  EXPECT_THROW(requireValid(q), std::invalid_argument);
}

}  // namespace
}  // namespace asr::nbv
