#include "core/common/random.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace asr {

double uniform01(std::mt19937_64& rng) {
  // 53 bits fill a double's mantissa exactly: every value k * 2^-53, k < 2^53, equally likely.
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
    throw std::invalid_argument("uniform: needs finite lo <= hi");
  // Two statements: a compiler may not fuse the multiply and the add into one FMA across them
  // (clang's default -ffp-contract=on fuses only within an expression), which would round
  // differently on machines that have FMA.
  const double offset = (hi - lo) * uniform01(rng);
  return lo + offset;
}

std::size_t uniformIndex(std::mt19937_64& rng, std::size_t n) {
  if (n == 0) throw std::invalid_argument("uniformIndex: n must be > 0");
  static_assert(std::mt19937_64::min() == 0 &&
                std::mt19937_64::max() == std::numeric_limits<std::uint64_t>::max());
  const auto m = static_cast<std::uint64_t>(n);
  // 2^64 mod m; outputs above 2^64 - 1 - rem would make rng() % m favour small results.
  const std::uint64_t rem = (std::numeric_limits<std::uint64_t>::max() % m + 1) % m;
  const std::uint64_t last = std::numeric_limits<std::uint64_t>::max() - rem;
  for (;;) {
    const std::uint64_t x = rng();
    if (x <= last) return static_cast<std::size_t>(x % m);
  }
}

int uniformInt(std::mt19937_64& rng, int lo, int hi) {
  if (lo > hi) throw std::invalid_argument("uniformInt: needs lo <= hi");
  const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  return static_cast<int>(lo + static_cast<std::int64_t>(uniformIndex(rng, span)));
}

double standardNormal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // in (0, 1]: the logarithm stays finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double normal(std::mt19937_64& rng, double mean, double sigma) {
  if (!std::isfinite(mean) || !std::isfinite(sigma) || sigma < 0)
    throw std::invalid_argument("normal: needs a finite mean and a finite sigma >= 0");
  const double offset = sigma * standardNormal(rng);  // no FMA: see uniform()
  return mean + offset;
}

bool bernoulli(std::mt19937_64& rng, double p) {
  if (!(p >= 0 && p <= 1)) throw std::invalid_argument("bernoulli: p must be in [0, 1]");
  return uniform01(rng) < p;
}

std::size_t discreteIndex(std::mt19937_64& rng, std::span<const double> weights) {
  if (weights.empty()) throw std::invalid_argument("discreteIndex: no weights");
  double sum = 0;
  for (const double w : weights) {
    if (!std::isfinite(w) || w < 0)
      throw std::invalid_argument("discreteIndex: weights must be finite and >= 0");
    sum += w;
  }
  if (!std::isfinite(sum)) throw std::invalid_argument("discreteIndex: the weights' sum overflows");
  if (sum == 0) throw std::invalid_argument("discreteIndex: all weights are zero");
  const double target = uniform01(rng) * sum;
  // The running sum is added up in the same order as `sum`, so its last value is `sum`.
  double running = 0;
  std::size_t last_positive = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] == 0) continue;
    running += weights[i];
    if (target < running) return i;
    last_positive = i;
  }
  return last_positive;  // target rounded up to the sum: the last index that can be chosen
}

}  // namespace asr
