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

// A median with its distribution-free 95 % interval: the order statistics of ranks
// n/2 -+ 1.96 sqrt(n)/2 (1-based, rounded; the normal approximation to the binomial, clamped to
// [1, n]), which hold the true median with about 95 % probability for any distribution.
struct MedianEstimate {
  int n = 0;  // values it is over; median and interval 0 when none
  double median = 0.0;
  Interval ci95;
};
MedianEstimate medianEstimate(std::vector<double> values);

}  // namespace asr::evaluation
