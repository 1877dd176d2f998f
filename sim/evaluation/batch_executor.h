#pragma once
// Running the variants of a batch on `jobs` threads (docs/evaluation.md, "Scale"). Every variant
// is independent (its own generator, world and robot), so the results do not depend on the
// number of threads; they are handed on in the order given, one at a time.

#include <functional>
#include <vector>

#include "sim/evaluation/variant_runs.h"

namespace asr::sim {

// Runs runVariant for every variant of `todo` on min(jobs, todo.size()) threads and calls
// `on_done` with each result in the order of `todo`, never from two threads at once. An exception
// in a variant (an internal error) stops the batch: the variants before it are handed on, then it
// is rethrown. When `stop` (if given) returns true, no further variant is started; the variants
// running finish, and those in order are handed on.
void runVariants(const BatchContext& ctx, const BatchSpec& spec,
                 const std::vector<VariantSpec>& todo, int jobs,
                 const std::function<void(const VariantRuns&)>& on_done,
                 const std::function<bool()>& stop = {});

}  // namespace asr::sim
