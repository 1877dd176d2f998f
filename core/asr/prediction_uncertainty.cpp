#include "core/asr/prediction_uncertainty.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace asr {

void widenPredictions(std::vector<Prediction>& predictions, const Eigen::Vector3d& pivot_W,
                      double sigma, std::mt19937_64& rng) {
  if (!(sigma >= 0) || !std::isfinite(sigma))
    throw std::invalid_argument("widenPredictions: sigma must be finite and >= 0");
  if (sigma == 0) return;
  for (Prediction& p : predictions) {
    const Eigen::AngleAxisd turn(sigma * standardNormal(rng), Eigen::Vector3d::UnitZ());
    // X_WO' = T(pivot) R T(-pivot) X_WO: the pose turned about the vertical through the pivot.
    const Pose3 X_WP = Eigen::Translation3d(pivot_W) * turn * Eigen::Translation3d(-pivot_W);
    p.X_WO = X_WP * p.X_WO;
  }
}

}  // namespace asr
