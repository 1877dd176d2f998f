#include "core/evaluation/reliability.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace asr::evaluation {
namespace {

double edge(int b) { return static_cast<double>(b) / kReliabilityBins; }

}  // namespace

int reliabilityBin(double p) {
  if (!(p >= 0.0 && p <= 1.0))
    throw std::invalid_argument("reliabilityBin: " + std::to_string(p) + " is not in [0, 1]");
  // floor(p * 10) can land one bin off the edges b / 10.0 (0.8999999999999999, below 0.9, times
  // 10 rounds to 9): the edges decide.
  int b = static_cast<int>(std::floor(p * kReliabilityBins));
  while (b > 0 && p < edge(b)) --b;
  while (b < kReliabilityBins - 1 && p >= edge(b + 1)) ++b;
  return std::min(b, kReliabilityBins - 1);
}

Reliability reliabilityOf(const std::vector<Prediction>& predictions) {
  Reliability out;
  std::vector<double> sum_p(kReliabilityBins, 0.0);
  std::vector<int> present(kReliabilityBins, 0);
  for (int b = 0; b < kReliabilityBins; ++b) out.bins.push_back({edge(b), edge(b + 1)});
  for (const Prediction& x : predictions) {
    const int b = reliabilityBin(x.p);
    ++out.bins[b].count;
    sum_p[b] += x.p;
    present[b] += x.present;
  }
  for (int b = 0; b < kReliabilityBins; ++b) {
    ReliabilityBin& bin = out.bins[b];
    out.count += bin.count;
    if (bin.count == 0) continue;
    bin.mean_predicted = sum_p[b] / bin.count;
    bin.observed_frequency = static_cast<double>(present[b]) / bin.count;
  }
  for (const ReliabilityBin& bin : out.bins)
    if (bin.count > 0)
      out.ece += static_cast<double>(bin.count) / out.count *
                 std::abs(bin.mean_predicted - bin.observed_frequency);
  return out;
}

}  // namespace asr::evaluation
