#pragma once
// The statistics of a batch evaluation (docs/evaluation.md, "Metrics").

#include <vector>

namespace asr::evaluation {

struct Interval {
  double lo = 0.0, hi = 0.0;
};

// The Wilson score interval of a binomial proportion `successes` / `n` at z (1.96: 95 %); [0, 1]
// for n = 0. Unlike the normal approximation it stays inside [0, 1] and is not empty at 0 or n
// successes, which small batches reach often.
Interval wilsonInterval(int successes, int n, double z = 1.96);

// The p-quantile (p in [0, 1]) of `values` by linear interpolation between order statistics
// (Hyndman and Fan's definition 7, the default of R and NumPy); 0 for no values.
double quantile(std::vector<double> values, double p);

}  // namespace asr::evaluation
