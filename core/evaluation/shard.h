#pragma once
// A shard of a batch (`--shard I/N`, docs/evaluation.md, "Running past one machine"): the runs
// whose variant number v has v mod N = I.

#include <optional>
#include <string>

namespace asr::evaluation {

struct Shard {
  int index = 0;  // I, in [0, count)
  int count = 1;  // N, in [1, kMaxShards]

  bool holds(int variant_number) const { return variant_number % count == index; }
  bool operator==(const Shard&) const = default;
};

inline constexpr int kMaxShards = 100000;

// Parses "I/N" (decimal integers, 0 <= I < N <= kMaxShards). Throws std::invalid_argument with
// a message that says what is wrong.
Shard parseShard(const std::string& spec);
std::string toString(const Shard& shard);  // "I/N"

}  // namespace asr::evaluation
