#include "core/evaluation/shard.h"

#include <stdexcept>

namespace asr::evaluation {
namespace {

// A decimal integer of at most 6 digits, or nothing.
std::optional<int> smallNumber(const std::string& text) {
  if (text.empty() || text.size() > 6) return std::nullopt;
  int value = 0;
  for (char ch : text) {
    if (ch < '0' || ch > '9') return std::nullopt;
    value = value * 10 + (ch - '0');
  }
  return value;
}

}  // namespace

Shard parseShard(const std::string& spec) {
  const auto slash = spec.find('/');
  const std::string usage = "shard '" + spec + "' ";
  if (slash == std::string::npos) throw std::invalid_argument(usage + "is not of the form I/N");
  const auto index = smallNumber(spec.substr(0, slash));
  const auto count = smallNumber(spec.substr(slash + 1));
  if (!index || !count)
    throw std::invalid_argument(usage + "is not of the form I/N with whole numbers I and N");
  if (*count < 1 || *count > kMaxShards)
    throw std::invalid_argument(usage + "needs 1 <= N <= " + std::to_string(kMaxShards));
  if (*index >= *count)
    throw std::invalid_argument(usage + "needs 0 <= I < N (shards are numbered from 0)");
  return {*index, *count};
}

std::string toString(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

}  // namespace asr::evaluation
