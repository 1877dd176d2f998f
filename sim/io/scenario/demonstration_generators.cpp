#include "sim/io/scenario/demonstration_generators.h"

#include <cmath>
#include <stdexcept>

namespace asr::sim {

std::vector<Pose3> slideSquare(const SlideSquare& rule) {
  if (!(rule.side > 0.0)) throw std::invalid_argument("slideSquare: side must be > 0");
  if (rule.samples <= 0) throw std::invalid_argument("slideSquare: samples must be > 0");
  if (rule.heights.size() > static_cast<std::size_t>(rule.samples))
    throw std::invalid_argument("slideSquare: more heights than samples");
  if (rule.phase < 0 || rule.phase >= rule.samples)
    throw std::invalid_argument("slideSquare: phase must be in [0, samples)");

  const auto n = static_cast<std::size_t>(rule.samples);
  const auto k = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double spacing = k > 1 ? rule.side / static_cast<double>(k - 1) : 0.0;
  const double half = k > 1 ? rule.side / 2.0 : 0.0;
  const Eigen::Vector3d centre = rule.X_WO_centre.translation();

  std::vector<Pose3> poses;
  poses.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + static_cast<std::size_t>(rule.phase)) % n;  // serpentine point
    const std::size_t row = j / k;
    const std::size_t step = j % k;
    const std::size_t column = (row % 2 == 0) ? step : k - 1 - step;
    Pose3 X_WO = rule.X_WO_centre;
    Eigen::Vector3d p(centre.x() - half + spacing * static_cast<double>(column),
                      centre.y() - half + spacing * static_cast<double>(row), centre.z());
    if (!rule.heights.empty()) p.z() = rule.heights[i * rule.heights.size() / n];
    X_WO.translation() = p;
    poses.push_back(X_WO);
  }
  return poses;
}

}  // namespace asr::sim
