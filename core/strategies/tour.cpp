#include "core/strategies/tour.h"

#include <algorithm>
#include <stdexcept>

namespace asr {
namespace {

// The last stop has no successor: leaving it costs nothing (the tour is open).
double edge(const Eigen::MatrixXd& cost, const std::vector<int>& path, std::size_t i,
            std::size_t j) {
  return j < path.size() ? cost(path[i], path[j]) : 0.0;
}

}  // namespace

std::vector<int> shortTour(const Eigen::MatrixXd& cost, int max_passes) {
  if (cost.rows() != cost.cols() || cost.rows() < 1)
    throw std::invalid_argument("shortTour: the cost matrix must be square with the start");
  const int n = static_cast<int>(cost.rows()) - 1;
  std::vector<bool> visited(static_cast<std::size_t>(n) + 1, false);
  std::vector<int> path{0};  // the start, then the stops
  for (int k = 0; k < n; ++k) {
    int best = -1;
    for (int j = 1; j <= n; ++j)
      if (!visited[j] && (best < 0 || cost(path.back(), j) < cost(path.back(), best))) best = j;
    visited[best] = true;
    path.push_back(best);
  }
  // 2-opt on the open path: reversing path[i..j] replaces edges (i-1, i) and (j, j+1).
  for (int pass = 0; pass < max_passes; ++pass) {
    bool improved = false;
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
      for (std::size_t j = i + 1; j < path.size(); ++j) {
        const double before = cost(path[i - 1], path[i]) + edge(cost, path, j, j + 1);
        const double after =
            cost(path[i - 1], path[j]) + (j + 1 < path.size() ? cost(path[i], path[j + 1]) : 0.0);
        if (after < before - 1e-12) {
          std::reverse(path.begin() + static_cast<std::ptrdiff_t>(i),
                       path.begin() + static_cast<std::ptrdiff_t>(j) + 1);
          improved = true;
        }
      }
    if (!improved) break;
  }
  return {path.begin() + 1, path.end()};
}

double tourCost(const Eigen::MatrixXd& cost, const std::vector<int>& order) {
  double total = 0;
  int at = 0;
  for (const int stop : order) total += cost(at, stop), at = stop;
  return total;
}

}  // namespace asr
