#pragma once
// The draws of the emplacement families, built on core/common/random.h so that the same seed
// gives the same variants on every platform (the standard library's distributions are
// implementation-defined).

#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "core/common/random.h"

namespace asr::evaluation {

// Uniform in [0, 1), from the top 53 bits of one draw: the module's.
using asr::uniform01;
// Uniform in [lo, hi): asr::uniform.
double uniformIn(std::mt19937_64& rng, double lo, double hi);
// A uniform index in [0, n), n > 0: floor(uniform01 * n), one draw. Not asr::uniformIndex (which
// is unbiased for every n): the variants were drawn with this one, and its bias, below n / 2^53,
// does not show at the family sizes.
int uniformIndex(std::mt19937_64& rng, int n);
// A point uniform over the disc of `radius` (m) around the origin.
Eigen::Vector2d uniformInDisc(std::mt19937_64& rng, double radius);
// An angle whose magnitude is uniform in [min, max] (rad) and whose sign is random.
double signedAngle(std::mt19937_64& rng, double min, double max);

// The seed of variant `variant` of a batch with seed `batch_seed` (SplitMix64 of the two), so
// that every variant has a stream of its own whatever the order the variants run in. Below
// 2^53, so that JSON readers that hold numbers as doubles read it exactly.
std::uint64_t variantSeed(std::uint64_t batch_seed, int variant);

}  // namespace asr::evaluation
