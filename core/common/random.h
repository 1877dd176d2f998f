#pragma once
// The one place random numbers come from (docs/conventions.md, "Random draws"). The engine is
// std::mt19937_64, whose output the standard fixes exactly; the standard's distribution classes
// (uniform real, normal, ...) are not fixed: each standard library computes them its own way, so
// the same seed would give other draws with another library. Every distribution here is written out
// from the engine's raw 64-bit outputs, so the same seed gives the same numbers on every compiler
// and standard library. The caller owns the engine and passes it in; nothing here keeps state
// between calls.
//
// Each function says how many engine outputs one call consumes. Draw one number per statement:
// the order in which a call's arguments are evaluated is unspecified (GCC right to left, clang
// left to right), so `f(uniform01(rng), uniform01(rng))` differs between compilers.

#include <cstddef>
#include <iterator>
#include <random>
#include <span>
#include <utility>

namespace asr {

// Uniform in [0, 1): the top 53 bits of one output, (rng() >> 11) * 2^-53. One output.
double uniform01(std::mt19937_64& rng);

// Uniform in [lo, hi): lo + (hi - lo) * uniform01(rng). One output. Throws
// std::invalid_argument unless lo and hi are finite and lo <= hi (lo == hi gives lo).
double uniform(std::mt19937_64& rng, double lo, double hi);

// Uniform integer in [0, n), unbiased: rng() % n, an output in the top remainder of 2^64 (the
// last 2^64 mod n values, which would favour small results) being rejected and drawn again.
// One output, except with probability (2^64 mod n) / 2^64 < n / 2^64 per output, also for
// n = 1. Throws std::invalid_argument for n == 0.
std::size_t uniformIndex(std::mt19937_64& rng, std::size_t n);

// Uniform integer in [lo, hi], both included: lo + uniformIndex(rng, hi - lo + 1). Outputs as
// uniformIndex. Throws std::invalid_argument for lo > hi.
int uniformInt(std::mt19937_64& rng, int lo, int hi);

// A standard normal draw, Box-Muller: sqrt(-2 ln(1 - u1)) cos(2 pi u2), u1 and u2 uniform01 in
// that order. Exactly two outputs; the pair's second value (the sine) is not kept. The only
// draws that go through the math library (std::log, std::cos): one whose log or cos is not
// correctly rounded may differ in the last bit; the integer and uniform draws are exact.
double standardNormal(std::mt19937_64& rng);

// Normal with `mean` and standard deviation `sigma`: mean + sigma * standardNormal(rng).
// Exactly two outputs, also for sigma = 0 (which gives mean). Throws std::invalid_argument
// unless mean is finite and sigma finite and >= 0.
double normal(std::mt19937_64& rng, double mean, double sigma);

// True with probability p: uniform01(rng) < p. One output, also for p = 0 and p = 1. Throws
// std::invalid_argument unless p is in [0, 1] (NaN is not).
bool bernoulli(std::mt19937_64& rng, double p);

// An index i with probability weights[i] / sum(weights): the first i whose running sum
// weights[0] + ... + weights[i] exceeds uniform01(rng) * sum. A zero weight is never chosen.
// One output. Throws std::invalid_argument for no weights, a negative, NaN or infinite weight,
// an all-zero set, or a sum that overflows.
std::size_t discreteIndex(std::mt19937_64& rng, std::span<const double> weights);

// Fisher-Yates shuffle of a random-access range: for i = size - 1 down to 1, swap element i with
// element uniformIndex(rng, i + 1). size - 1 calls of uniformIndex (none for fewer than two
// elements); every permutation is equally likely.
template <class Container>
void shuffle(std::mt19937_64& rng, Container& c) {
  using std::swap;
  const std::size_t n = std::size(c);
  for (std::size_t i = n; i-- > 1;) {
    const std::size_t j = uniformIndex(rng, i + 1);
    swap(c[i], c[j]);
  }
}

}  // namespace asr
