#pragma once
// What a batch evaluation runs (docs/evaluation.md, "The command"): one family at one or more
// magnitudes, N variants at each, every variant with every strategy. Variants are numbered
// magnitude by magnitude; shards split by that number.

#include <cstdint>
#include <string>
#include <vector>

#include "core/evaluation/emplacement_family.h"
#include "core/evaluation/shard.h"
#include "sim/search_run.h"

namespace asr::sim {

struct BatchSpec {
  evaluation::Family family = evaluation::Family::Start;
  std::vector<double> magnitudes;  // scale factors, in the order given
  int runs = 1;                    // variants per magnitude
  std::uint64_t seed = 1;          // the batch's; each variant's is variantSeed(seed, variant)
  std::vector<std::string> strategies;
  evaluation::Shard shard;
};

struct VariantSpec {
  int number = 0;  // magnitude index * runs + variant: the order of runs.jsonl
  double magnitude = 0.0;
  int variant = 0;  // within its magnitude
  std::uint64_t seed = 0;
};

// The variants of `spec` that its shard holds, in number order. Variant v has the same seed at
// every magnitude, so a sweep varies the magnitude of the same draws (docs/evaluation.md).
std::vector<VariantSpec> batchVariants(const BatchSpec& spec);

// The strategy names of `spec`, in its order ("asr", "us").
std::vector<std::string> strategyNames(const BatchSpec& spec);

}  // namespace asr::sim
