// Predictions widened by the orientation error: turned about the vertical through the pivot, by
// an angle that spreads poses in proportion to their distance from it, the same for one seed.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/asr/prediction_uncertainty.h"
#include "core/geometry/angles.h"

namespace asr {
namespace {

std::vector<Prediction> posesAt(const Eigen::Vector3d& p, int n) {
  return std::vector<Prediction>(n,
                                 Prediction{ObjectId{0}, makePlanarPose(p.x(), p.y(), 0, p.z())});
}

TEST(PredictionUncertainty, StandardNormalHasMeanZeroAndUnitVariance) {
  std::mt19937_64 rng(7);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = standardNormal(rng);
    ASSERT_TRUE(std::isfinite(x));
    sum += x, sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(PredictionUncertainty, ZeroSigmaChangesNothingAndDrawsNothing) {
  auto poses = posesAt({3, 1, 0.75}, 5);
  std::mt19937_64 rng(1), untouched(1);
  widenPredictions(poses, Eigen::Vector3d(1, 1, 0.75), 0.0, rng);
  for (const auto& p : poses) EXPECT_TRUE(p.X_WO.isApprox(makePlanarPose(3, 1, 0, 0.75)));
  EXPECT_EQ(rng(), untouched());
}

// Sec. VII-C: the error grows with the relation's length. Poses 1 m and 4 m from the pivot
// keep their distance and height, turn with their orientation, and spread 4 times as far.
TEST(PredictionUncertainty, SpreadGrowsWithTheDistanceFromThePivot) {
  const Eigen::Vector3d pivot(1, 1, 0.75);
  const double sigma = degToRad(5);
  std::mt19937_64 rng(3);
  auto near = posesAt({2, 1, 0.75}, 4000), far = posesAt({5, 1, 0.75}, 4000);
  widenPredictions(near, pivot, sigma, rng);
  widenPredictions(far, pivot, sigma, rng);
  const auto spread = [&](const std::vector<Prediction>& poses, double radius) {
    double sum2 = 0;
    for (const auto& p : poses) {
      const Eigen::Vector3d d = p.X_WO.translation() - pivot;
      EXPECT_NEAR(d.norm(), radius, 1e-9);
      EXPECT_NEAR(p.X_WO.translation().z(), 0.75, 1e-12);
      // The object turned by the same angle as its position about the pivot.
      const double about_pivot = std::atan2(d.y(), d.x());
      const Eigen::Vector3d x_W = p.X_WO.linear().col(0);
      EXPECT_NEAR(std::atan2(x_W.y(), x_W.x()), about_pivot, 1e-9);
      sum2 += d.y() * d.y();
    }
    return std::sqrt(sum2 / static_cast<double>(poses.size()));
  };
  const double s_near = spread(near, 1.0), s_far = spread(far, 4.0);
  EXPECT_NEAR(s_near, 1.0 * sigma, 0.05 * sigma);
  EXPECT_NEAR(s_far, 4.0 * sigma, 0.2 * sigma);
}

TEST(PredictionUncertainty, SameSeedSameCloud) {
  auto a = posesAt({4, 2, 0.75}, 50), b = a;
  std::mt19937_64 ra(11), rb(11);
  widenPredictions(a, Eigen::Vector3d(1, 1, 0), 0.1, ra);
  widenPredictions(b, Eigen::Vector3d(1, 1, 0), 0.1, rb);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].X_WO.isApprox(b[i].X_WO, 0));
}

TEST(PredictionUncertainty, BadSigmaThrows) {
  auto poses = posesAt({1, 1, 0}, 1);
  std::mt19937_64 rng(1);
  EXPECT_THROW(widenPredictions(poses, Eigen::Vector3d::Zero(), -0.1, rng), std::invalid_argument);
  EXPECT_THROW(widenPredictions(poses, Eigen::Vector3d::Zero(), NAN, rng), std::invalid_argument);
}

}  // namespace
}  // namespace asr
