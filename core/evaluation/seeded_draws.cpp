#include "core/evaluation/seeded_draws.h"

#include <cmath>

#include "core/geometry/angles.h"

namespace asr::evaluation {

double uniformIn(std::mt19937_64& rng, double lo, double hi) { return uniform(rng, lo, hi); }

int uniformIndex(std::mt19937_64& rng, int n) {
  const int i = static_cast<int>(uniform01(rng) * n);
  return i < n ? i : n - 1;
}

Eigen::Vector2d uniformInDisc(std::mt19937_64& rng, double radius) {
  const double r = radius * std::sqrt(uniform01(rng));  // area-uniform
  const double a = 2.0 * kPi * uniform01(rng);
  return {r * std::cos(a), r * std::sin(a)};
}

double signedAngle(std::mt19937_64& rng, double min, double max) {
  const double magnitude = uniformIn(rng, min, max);
  return uniform01(rng) < 0.5 ? -magnitude : magnitude;
}

std::uint64_t variantSeed(std::uint64_t batch_seed, int variant) {
  std::uint64_t z = batch_seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(variant) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return (z ^ (z >> 31)) & ((std::uint64_t{1} << 53) - 1);  // exact in every JSON reader
}

}  // namespace asr::evaluation
