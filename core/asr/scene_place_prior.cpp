#include "core/asr/scene_place_prior.h"

#include <cmath>
#include <stdexcept>

namespace asr {

std::vector<double> scenePlacePrior(const std::vector<Eigen::Vector3d>& samples_W,
                                    const std::vector<Eigen::Vector3d>& demonstrated_W,
                                    double radius, double demonstration_weight) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("scene place prior: radius must be > 0");
  if (!(demonstration_weight >= 0 && demonstration_weight <= 1))
    throw std::invalid_argument("scene place prior: demonstration weight must be in [0, 1]");
  const std::size_t n = samples_W.size();
  if (n == 0) return {};
  std::vector<double> demonstrated(n, 0.0);
  int positions = 0;  // demonstrated positions some sample is near
  std::vector<std::size_t> near;
  for (const Eigen::Vector3d& p : demonstrated_W) {
    near.clear();
    for (std::size_t k = 0; k < n; ++k)
      if ((samples_W[k] - p).norm() <= radius) near.push_back(k);
    if (near.empty()) continue;
    ++positions;
    for (const std::size_t k : near) demonstrated[k] += 1.0 / static_cast<double>(near.size());
  }
  const double w = positions > 0 ? demonstration_weight : 0.0;
  std::vector<double> prior(n);
  for (std::size_t k = 0; k < n; ++k)
    prior[k] =
        (1 - w) / static_cast<double>(n) + (positions > 0 ? w * demonstrated[k] / positions : 0.0);
  return prior;
}

}  // namespace asr
