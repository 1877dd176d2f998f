#pragma once
// The reliability table of presence predictions (docs/evaluation.md, "Reliability"): the
// predicted probabilities in kReliabilityBins equal bins [0, 0.1), ..., [0.8, 0.9), [0.9, 1.0]
// (the last closed), per bin the count, the mean predicted probability and the observed
// frequency of presence, and the expected calibration error
//   ECE = sum_b (n_b / N) |mean_pred_b - freq_b|
// (Naeini et al. 2015; Guo et al. 2017): 0 for predictions that are right as often as they say.

#include <vector>

namespace asr::evaluation {

inline constexpr int kReliabilityBins = 10;

struct ReliabilityBin {
  double lo = 0.0, hi = 0.0;        // [lo, hi), the last bin [lo, hi]
  int count = 0;                    // predictions in the bin
  double mean_predicted = 0.0;      // of those predictions; 0 for an empty bin
  double observed_frequency = 0.0;  // share of them whose scene was present; 0 for an empty bin
};

struct Reliability {
  std::vector<ReliabilityBin> bins;  // kReliabilityBins, ascending
  int count = 0;                     // N: predictions in all bins
  double ece = 0.0;                  // 0 when there are none
};

struct Prediction {
  double p = 0.0;  // in [0, 1]
  bool present = false;
};

// The bin of p: b with b/10 <= p < (b+1)/10 (the edges as doubles b / 10.0), 9 for p = 1.
// Throws std::invalid_argument for p outside [0, 1].
int reliabilityBin(double p);

Reliability reliabilityOf(const std::vector<Prediction>& predictions);

}  // namespace asr::evaluation
