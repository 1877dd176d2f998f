#include "core/geometry/quaternion.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"

namespace asr {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Quaterniond aboutZ(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

TEST(IsUnitQuaternion, ChecksNormAndFiniteness) {
  EXPECT_TRUE(isUnitQuaternion(Eigen::Vector4d(1, 0, 0, 0)));
  EXPECT_TRUE(isUnitQuaternion(Eigen::Vector4d(0.5, 0.5, 0.5, 0.5)));
  EXPECT_TRUE(isUnitQuaternion(Eigen::Vector4d(1.0005, 0, 0, 0)));
  EXPECT_FALSE(isUnitQuaternion(Eigen::Vector4d(1.01, 0, 0, 0)));
  EXPECT_TRUE(isUnitQuaternion(Eigen::Vector4d(1.01, 0, 0, 0), 0.02));
  EXPECT_FALSE(isUnitQuaternion(Eigen::Vector4d(0, 0, 0, 0)));
  EXPECT_FALSE(isUnitQuaternion(Eigen::Vector4d(kNaN, 0, 0, 0)));
}

TEST(IsFiniteQuaternion, RejectsNanAndInfinity) {
  EXPECT_TRUE(isFiniteQuaternion(Eigen::Vector4d(2, 3, 4, 5)));
  EXPECT_FALSE(isFiniteQuaternion(Eigen::Vector4d(1, kNaN, 0, 0)));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(isFiniteQuaternion(Eigen::Vector4d(1, 0, 0, inf)));
}

TEST(NormalizedOrThrow, NormalisesOrThrows) {
  const Eigen::Quaterniond q = normalizedOrThrow(Eigen::Quaterniond(2, 0, 0, 0));
  EXPECT_DOUBLE_EQ(q.w(), 1.0);
  EXPECT_DOUBLE_EQ(q.norm(), 1.0);
  const Eigen::Quaterniond r = normalizedOrThrow(Eigen::Quaterniond(0, 3, 0, 4));
  EXPECT_DOUBLE_EQ(r.x(), 0.6);
  EXPECT_DOUBLE_EQ(r.z(), 0.8);
  EXPECT_THROW(normalizedOrThrow(Eigen::Quaterniond(0, 0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(normalizedOrThrow(Eigen::Quaterniond(kNaN, 0, 0, 0)), std::invalid_argument);
}

TEST(AngleBetween, DoubleCoverGivesZero) {
  const Eigen::Quaterniond q = quaternionFromRpy(0.3, -0.2, 1.1);
  const Eigen::Quaterniond minus_q(-q.coeffs());
  EXPECT_NEAR(angleBetween(q, minus_q), 0.0, 1e-12);
  EXPECT_NEAR(angleBetween(q, q), 0.0, 1e-12);
}

TEST(AngleBetween, HandComputedAngles) {
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  EXPECT_NEAR(angleBetween(id, aboutZ(kPi / 2)), kPi / 2, 1e-12);
  EXPECT_NEAR(angleBetween(aboutZ(kPi / 2), id), kPi / 2, 1e-12);
  EXPECT_NEAR(angleBetween(aboutZ(degToRad(170)), aboutZ(degToRad(-170))), degToRad(20), 1e-12);
  EXPECT_NEAR(angleBetween(id, aboutZ(kPi)), kPi, 1e-12);
  // The angle never exceeds pi: 270 deg one way is 90 deg the other.
  EXPECT_NEAR(angleBetween(id, aboutZ(degToRad(270))), kPi / 2, 1e-12);
}

TEST(AngleBetween, NearlyIdenticalIsTinyAndNotNan) {
  const Eigen::Quaterniond a = quaternionFromRpy(0.1, 0.2, 0.3);
  const Eigen::Quaterniond b = a * aboutZ(1e-9);
  const double angle = angleBetween(a, b);
  EXPECT_FALSE(std::isnan(angle));
  EXPECT_NEAR(angle, 1e-9, 1e-12);
  // A slightly denormalised copy must not make acos-style formulas blow up.
  const Eigen::Quaterniond scaled(a.coeffs() * (1.0 + 1e-12));
  EXPECT_FALSE(std::isnan(angleBetween(a, scaled)));
  EXPECT_NEAR(angleBetween(a, scaled), 0.0, 1e-9);
}

TEST(AverageQuaternions, SymmetricPairAboutZIsIdentity) {
  const std::vector<Eigen::Quaterniond> qs = {aboutZ(degToRad(30)), aboutZ(degToRad(-30))};
  const Eigen::Quaterniond mean = averageQuaternions(qs);
  EXPECT_NEAR(angleBetween(mean, Eigen::Quaterniond::Identity()), 0.0, 1e-12);
  EXPECT_GE(mean.w(), 0.0);
}

TEST(AverageQuaternions, InsensitiveToInputSigns) {
  const std::vector<Eigen::Quaterniond> qs = {aboutZ(degToRad(10)),
                                              Eigen::Quaterniond(-aboutZ(degToRad(30)).coeffs())};
  const Eigen::Quaterniond mean = averageQuaternions(qs);
  EXPECT_NEAR(angleBetween(mean, aboutZ(degToRad(20))), 0.0, 1e-12);
  EXPECT_GE(mean.w(), 0.0);
}

TEST(AverageQuaternions, OutputHasNonNegativeW) {
  // A single input with w < 0 comes back as the same rotation with w > 0.
  const Eigen::Quaterniond q(-aboutZ(1.0).coeffs());
  const Eigen::Quaterniond mean = averageQuaternions({q});
  EXPECT_GT(mean.w(), 0.0);
  EXPECT_NEAR(mean.w(), std::cos(0.5), 1e-12);
  EXPECT_NEAR(mean.z(), std::sin(0.5), 1e-12);
}

TEST(AverageQuaternions, WeightsPullTowardsHeavierInput) {
  const std::vector<Eigen::Quaterniond> qs = {aboutZ(0.0), aboutZ(degToRad(40))};
  const std::vector<double> only_second = {0.0, 1.0};
  EXPECT_NEAR(angleBetween(averageQuaternions(qs, &only_second), qs[1]), 0.0, 1e-12);
  const std::vector<double> uneven = {3.0, 1.0};
  const Eigen::Quaterniond mean = averageQuaternions(qs, &uneven);
  const double yaw = 2.0 * std::atan2(mean.z(), mean.w());
  EXPECT_GT(yaw, 0.0);
  EXPECT_LT(yaw, degToRad(20));
  // Markley's mean of two rotations about one axis: tan(2 phi) = w2 sin(2a) / (w1 + w2 cos(2a)),
  // with a = half the 40 deg rotation and phi the half angle of the mean.
  const double a = degToRad(20);
  const double phi = 0.5 * std::atan2(1.0 * std::sin(2 * a), 3.0 + 1.0 * std::cos(2 * a));
  EXPECT_NEAR(yaw, 2.0 * phi, 1e-12);
}

TEST(AverageQuaternions, RejectsBadInput) {
  EXPECT_THROW(averageQuaternions({}), std::invalid_argument);
  const std::vector<Eigen::Quaterniond> qs = {aboutZ(0.1), aboutZ(0.2)};
  const std::vector<double> wrong_size = {1.0};
  EXPECT_THROW(averageQuaternions(qs, &wrong_size), std::invalid_argument);
  const std::vector<double> negative = {1.0, -1.0};
  EXPECT_THROW(averageQuaternions(qs, &negative), std::invalid_argument);
  const std::vector<double> zeros = {0.0, 0.0};
  EXPECT_THROW(averageQuaternions(qs, &zeros), std::invalid_argument);
  const std::vector<double> nan = {1.0, kNaN};
  EXPECT_THROW(averageQuaternions(qs, &nan), std::invalid_argument);
  EXPECT_THROW(averageQuaternions({Eigen::Quaterniond(0, 0, 0, 0)}), std::invalid_argument);
}

TEST(QuaternionFromRpy, SingleAxesAndOrder) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  EXPECT_TRUE((quaternionFromRpy(0, 0, kPi / 2) * x).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE((quaternionFromRpy(0, kPi / 2, 0) * x).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
  EXPECT_TRUE((quaternionFromRpy(kPi / 2, 0, 0) * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  // Roll first, yaw last: y -> (roll 90) z -> (pitch 90) x -> (yaw 90) y.
  EXPECT_TRUE((quaternionFromRpy(kPi / 2, kPi / 2, kPi / 2) * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(quaternionFromRpy(0.1, 0.2, 0.3).toRotationMatrix().isApprox(expected, 1e-12));
}

TEST(AngleBetweenVectors, HandComputedAndEdgeCases) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  EXPECT_NEAR(angleBetweenVectors(x, Eigen::Vector3d(0, 2, 0)), kPi / 2, 1e-12);
  EXPECT_NEAR(angleBetweenVectors(x, Eigen::Vector3d(1, 1, 0)), kPi / 4, 1e-12);
  EXPECT_NEAR(angleBetweenVectors(x, -3.0 * x), kPi, 1e-12);
  EXPECT_EQ(angleBetweenVectors(x, 5.0 * x), 0.0);
  EXPECT_NEAR(angleBetweenVectors(x, Eigen::Vector3d(1, 1e-9, 0)), 1e-9, 1e-15);
  EXPECT_THROW(angleBetweenVectors(x, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(AngleBetween, MatchesAngleAxisOnRandomRotations) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond a =
        normalizedOrThrow(Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)));
    const Eigen::Quaterniond b =
        normalizedOrThrow(Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)));
    const double expected = Eigen::AngleAxisd(a.conjugate() * b).angle();
    EXPECT_NEAR(angleBetween(a, b), std::min(expected, kTwoPi - expected), 1e-9);
  }
}

}  // namespace
}  // namespace asr
