#include "sim/evaluation/batch_plan.h"

#include "core/evaluation/seeded_draws.h"

namespace asr::sim {

std::vector<VariantSpec> batchVariants(const BatchSpec& spec) {
  std::vector<VariantSpec> out;
  for (std::size_t m = 0; m < spec.magnitudes.size(); ++m) {
    for (int v = 0; v < spec.runs; ++v) {
      const int number = static_cast<int>(m) * spec.runs + v;
      if (!spec.shard.holds(number)) continue;
      out.push_back({number, spec.magnitudes[m], v, evaluation::variantSeed(spec.seed, v)});
    }
  }
  return out;
}

std::vector<std::string> strategyNames(const BatchSpec& spec) {
  std::vector<std::string> out;
  for (const std::string& s : spec.strategies) out.push_back(s);
  return out;
}

}  // namespace asr::sim
