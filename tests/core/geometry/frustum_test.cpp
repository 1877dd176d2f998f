#include "core/geometry/frustum.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"

namespace asr {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The original system's parameters: 30 x 20 deg, 0.4 .. 1.5 m.
const FrustumParams kDefault{};

// p_C from a depth along the view axis and angles off it to the left (y) and up (z).
Eigen::Vector3d atAngles(double depth, double left, double up) {
  return Eigen::Vector3d(depth, depth * std::tan(left), depth * std::tan(up));
}

TEST(FrustumParams, DefaultsAreTheOriginalSystems) {
  EXPECT_DOUBLE_EQ(kDefault.fovx, degToRad(30));
  EXPECT_DOUBLE_EQ(kDefault.fovy, degToRad(20));
  EXPECT_DOUBLE_EQ(kDefault.ncp, 0.4);
  EXPECT_DOUBLE_EQ(kDefault.fcp, 1.5);
  EXPECT_NO_THROW(validate(kDefault));
}

std::string validationMessage(const FrustumParams& p) {
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FrustumParams, ValidateNamesTheBadField) {
  FrustumParams p;
  p.ncp = 1.5;
  EXPECT_NE(validationMessage(p).find("fcp"), std::string::npos);  // ncp == fcp
  p.ncp = 2.0;
  EXPECT_NE(validationMessage(p).find("fcp"), std::string::npos);  // ncp > fcp
  p = FrustumParams{};
  p.ncp = 0.0;
  EXPECT_NE(validationMessage(p).find("ncp"), std::string::npos);
  p = FrustumParams{};
  p.fovx = -0.1;
  EXPECT_NE(validationMessage(p).find("fovx"), std::string::npos);
  p = FrustumParams{};
  p.fovy = M_PI;
  EXPECT_NE(validationMessage(p).find("fovy"), std::string::npos);
  p = FrustumParams{};
  p.fovy = kNaN;
  EXPECT_NE(validationMessage(p).find("fovy"), std::string::npos);
  p = FrustumParams{};
  p.ncp = kNaN;
  EXPECT_NE(validationMessage(p).find("ncp"), std::string::npos);
  p = FrustumParams{};
  p.fcp = std::numeric_limits<double>::infinity();
  EXPECT_NE(validationMessage(p).find("fcp"), std::string::npos);
}

TEST(Frustum, ConstructorValidates) {
  FrustumParams bad;
  bad.fovx = 0.0;
  EXPECT_THROW(Frustum(Pose3::Identity(), bad), std::invalid_argument);
  Pose3 nan_pose = Pose3::Identity();
  nan_pose.translation().y() = kNaN;
  EXPECT_THROW(Frustum(nan_pose, kDefault), std::invalid_argument);
}

TEST(Frustum, ClippingPlanesOnTheAxis) {
  const Frustum f(Pose3::Identity(), kDefault);
  EXPECT_TRUE(f.contains(Eigen::Vector3d(0.4, 0, 0)));
  EXPECT_TRUE(f.contains(Eigen::Vector3d(1.5, 0, 0)));
  EXPECT_TRUE(f.contains(Eigen::Vector3d(1.0, 0, 0)));
  EXPECT_FALSE(f.contains(Eigen::Vector3d(0.399, 0, 0)));
  EXPECT_FALSE(f.contains(Eigen::Vector3d(1.501, 0, 0)));
  EXPECT_FALSE(f.contains(Eigen::Vector3d(0, 0, 0)));
  EXPECT_FALSE(f.contains(Eigen::Vector3d(-1.0, 0, 0)));  // behind the camera
  EXPECT_FALSE(f.contains(Eigen::Vector3d(kNaN, 0, 0)));
}

TEST(Frustum, FieldOfViewEdges) {
  const Frustum f(Pose3::Identity(), kDefault);
  const double hx = kDefault.fovx / 2, hy = kDefault.fovy / 2;
  // Exactly on the edges counts as inside.
  EXPECT_TRUE(f.contains(Eigen::Vector3d(1.0, std::tan(hx), 0)));
  EXPECT_TRUE(f.contains(Eigen::Vector3d(1.0, -std::tan(hx), 0)));
  EXPECT_TRUE(f.contains(Eigen::Vector3d(1.0, 0, std::tan(hy))));
  EXPECT_TRUE(f.contains(Eigen::Vector3d(1.0, 0, -std::tan(hy))));
  EXPECT_TRUE(f.contains(Eigen::Vector3d(1.0, std::tan(hx), std::tan(hy))));
  // Just outside.
  EXPECT_FALSE(f.contains(atAngles(1.0, hx + 1e-6, 0)));
  EXPECT_FALSE(f.contains(atAngles(1.0, -hx - 1e-6, 0)));
  EXPECT_FALSE(f.contains(atAngles(1.0, 0, hy + 1e-6)));
  EXPECT_FALSE(f.contains(atAngles(1.0, 0, -hy - 1e-6)));
  // Just inside.
  EXPECT_TRUE(f.contains(atAngles(1.0, hx - 1e-6, hy - 1e-6)));
  // Behind the camera, mirrored through the centre, is out.
  EXPECT_FALSE(f.contains(Eigen::Vector3d(-1.0, 0.01, 0.01)));
}

TEST(Frustum, WiderThanTall) {
  const Frustum f(Pose3::Identity(), kDefault);
  EXPECT_TRUE(f.contains(atAngles(1.0, degToRad(12), 0)));   // 12 deg left: in (half 15)
  EXPECT_TRUE(f.contains(atAngles(1.0, degToRad(-12), 0)));  // 12 deg right: in
  EXPECT_FALSE(f.contains(atAngles(1.0, 0, degToRad(12))));  // 12 deg up: out (half 10)
  EXPECT_FALSE(f.contains(atAngles(1.0, 0, degToRad(-12))));
}

TEST(Frustum, RotatedCameraAgreesWithHandComputation) {
  // Camera at (2, 3, 1.2) turned 90 deg about +z: it looks along world +y, its left is world -x.
  const Pose3 X_WC = makePlanarPose(2.0, 3.0, kPi / 2, 1.2);
  const Frustum f(X_WC, kDefault);
  EXPECT_TRUE(f.contains(Eigen::Vector3d(2.0, 4.0, 1.2)));          // 1 m ahead
  EXPECT_FALSE(f.contains(Eigen::Vector3d(3.0, 3.0, 1.2)));         // world +x is to the right side
  EXPECT_FALSE(f.contains(Eigen::Vector3d(2.0, 2.0, 1.2)));         // behind
  EXPECT_TRUE(f.contains(Eigen::Vector3d(2.0 - 0.25, 4.0, 1.2)));   // 14 deg left
  EXPECT_FALSE(f.contains(Eigen::Vector3d(2.0 - 0.28, 4.0, 1.2)));  // 15.6 deg left
  EXPECT_TRUE(f.contains(Eigen::Vector3d(2.0, 4.0, 1.2 + 0.17)));   // 9.6 deg up
  EXPECT_FALSE(f.contains(Eigen::Vector3d(2.0, 4.0, 1.2 + 0.18)));  // 10.2 deg up
  EXPECT_FALSE(f.contains(Eigen::Vector3d(2.0, 3.0 + 0.39, 1.2)));  // before ncp
  EXPECT_TRUE(f.contains(Eigen::Vector3d(2.0, 3.0 + 1.49, 1.2)));
  EXPECT_FALSE(f.contains(Eigen::Vector3d(2.0, 3.0 + 1.51, 1.2)));  // past fcp
}

TEST(Frustum, TiltedCamera) {
  // Tilted 30 deg up: a point 30 deg above the horizon is on the axis.
  Pose3 X_WC = panTiltRotation(0.0, degToRad(30));
  X_WC.translation() = Eigen::Vector3d(0, 0, 1);
  const Frustum f(X_WC, kDefault);
  EXPECT_TRUE(f.contains(Eigen::Vector3d(std::cos(degToRad(30)), 0, 1 + std::sin(degToRad(30)))));
  EXPECT_FALSE(f.contains(Eigen::Vector3d(1.0, 0, 1.0)));  // the horizon is 30 deg below the axis
}

TEST(Frustum, AccessorsReturnInputs) {
  const Pose3 X_WC = makePlanarPose(1, 2, 0.3, 1.1);
  FrustumParams p;
  p.fcp = 3.0;
  const Frustum f(X_WC, p);
  EXPECT_TRUE(f.pose().isApprox(X_WC));
  EXPECT_EQ(f.params().fcp, 3.0);
}

TEST(Frustum, CornersInCameraFrame) {
  const Frustum f(Pose3::Identity(), kDefault);
  const auto c = f.corners();
  const double tx = std::tan(kDefault.fovx / 2), ty = std::tan(kDefault.fovy / 2);
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector3d(0.4, 0.4 * tx, 0.4 * ty)));
  EXPECT_TRUE(c[1].isApprox(Eigen::Vector3d(0.4, -0.4 * tx, 0.4 * ty)));
  EXPECT_TRUE(c[2].isApprox(Eigen::Vector3d(0.4, -0.4 * tx, -0.4 * ty)));
  EXPECT_TRUE(c[3].isApprox(Eigen::Vector3d(0.4, 0.4 * tx, -0.4 * ty)));
  EXPECT_TRUE(c[4].isApprox(Eigen::Vector3d(1.5, 1.5 * tx, 1.5 * ty)));
  EXPECT_TRUE(c[6].isApprox(Eigen::Vector3d(1.5, -1.5 * tx, -1.5 * ty)));
}

TEST(Frustum, CornersLieOnTheirPlanesAndInside) {
  const Pose3 X_WC = lookAt(Eigen::Vector3d(1, 2, 1.3), Eigen::Vector3d(3, 1, 0.7));
  const Frustum f(X_WC, kDefault);
  const auto corners = f.corners();
  const auto planes = f.planes();
  // Which corners lie on which plane (near, far, left, right, top, bottom).
  const int on_plane[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 3, 4, 7},
                              {1, 2, 5, 6}, {0, 1, 4, 5}, {2, 3, 6, 7}};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(planes[i].head<3>().norm(), 1.0, 1e-12);
    for (int k : on_plane[i]) {
      EXPECT_NEAR(planes[i].head<3>().dot(corners[k]) + planes[i](3), 0.0, 1e-12)
          << "plane " << i << " corner " << k;
    }
    for (const auto& c : corners) EXPECT_GE(planes[i].head<3>().dot(c) + planes[i](3), -1e-12);
  }
  // The camera centre is on all four side planes.
  for (int i = 2; i < 6; ++i) {
    EXPECT_NEAR(planes[i].head<3>().dot(X_WC.translation()) + planes[i](3), 0.0, 1e-12);
  }
}

TEST(Frustum, PlanesAgreeWithContainsOnRandomPoints) {
  const Pose3 X_WC = lookAt(Eigen::Vector3d(0.5, -1, 1.4), Eigen::Vector3d(1.5, 0, 0.9));
  const Frustum f(X_WC, kDefault);
  const auto planes = f.planes();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p = X_WC.translation() + Eigen::Vector3d(u(rng), u(rng), u(rng));
    bool by_planes = true;
    for (const auto& pl : planes) by_planes = by_planes && pl.head<3>().dot(p) + pl(3) >= 0.0;
    EXPECT_EQ(f.contains(p), by_planes) << p.transpose();
    inside += by_planes;
  }
  EXPECT_GT(inside, 50);  // the sample must actually reach the frustum
}

}  // namespace
}  // namespace asr
