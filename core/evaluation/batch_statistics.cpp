#include "core/evaluation/batch_statistics.h"

#include <algorithm>
#include <cmath>

namespace asr::evaluation {

Interval wilsonInterval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double h = p * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

MedianEstimate medianEstimate(std::vector<double> values) {
  MedianEstimate e;
  e.n = static_cast<int>(values.size());
  if (values.empty()) return e;
  std::sort(values.begin(), values.end());
  e.median = quantile(values, 0.5);
  const double half_width = 1.96 * std::sqrt(static_cast<double>(e.n)) / 2;
  const auto rank = [&](double r) {  // 1-based, clamped
    return std::clamp(static_cast<int>(std::lround(r)), 1, e.n);
  };
  e.ci95 = {values[rank(e.n / 2.0 - half_width) - 1], values[rank(1 + e.n / 2.0 + half_width) - 1]};
  return e;
}

}  // namespace asr::evaluation
