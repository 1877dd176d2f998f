#pragma once
// The one list of search strategies (docs/strategies.md): name, one-line description, whether it
// is an oracle, its factory and its budget. `asr run --strategy`, `asr evaluate --strategy`,
// `asr experiments`, `asr figures` and every --help read it. Adding a strategy: one file with
// its class and factory, and one line in registry.cpp.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/asr/asr_loop.h"
#include "core/asr/asr_parameters.h"
#include "core/asr/uninformed_search_params.h"
#include "core/episode/budget.h"
#include "core/episode/ground_truth.h"
#include "core/episode/identity_catalogue.h"
#include "core/episode/strategy.h"
#include "core/ism/ism_model.h"
#include "core/world/detector_model.h"
#include "core/world/known_world.h"

namespace asr {

// Everything a strategy is made from. Nothing here says where the objects stand.
struct StrategyInputs {
  std::shared_ptr<const IdentityCatalogue> catalogue;  // the episode's
  KnownWorld world;
  const ism::SceneModelSet& models;  // learnt from the demonstrations; outlives the strategy
  AsrParameters params;              // the scenario's, with the run's overrides
  UninformedSearchParams us;         // the tour's planning (US, ASR's direct search)
  std::uint64_t seed = 1;            // of every random draw the strategy makes
  AsrCallbacks callbacks;            // observers: steps (pictures), transitions, NBV problems
  DetectorModel detector;            // the detector's rule and miss rate, as the robot knows it
};

// Makes the strategy. `truth` is the door to ground truth: the constellation's objects, given
// to an oracle entry alone and null for every other.
using StrategyFactory = std::function<std::unique_ptr<Strategy>(const StrategyInputs& inputs,
                                                                const GroundTruth* truth)>;
using BudgetRule = std::function<Budget(const StrategyInputs& inputs)>;

struct StrategyEntry {
  std::string name;         // as --strategy writes it
  std::string description;  // one line, for --help and docs
  bool oracle;              // sees ground truth: labelled an oracle in every output
  StrategyFactory make;
  BudgetRule budget;
};

// Every built-in strategy, in the order --help lists them.
const std::vector<StrategyEntry>& strategyRegistry();
// Adds a strategy made outside the library (a Python class, docs/python.md) under entry.name,
// found by findStrategy from then on, wherever a built-in one is. A name registered before is
// replaced (entries handed out stay valid: none is ever freed). Throws std::invalid_argument for
// an empty name, a built-in's name, or an entry without a factory or budget rule.
// Thread-safe.
void registerStrategy(StrategyEntry entry);
// The entry named `name` (built-in first, then registered); throws std::invalid_argument naming
// every strategy otherwise. Thread-safe.
const StrategyEntry& findStrategy(const std::string& name);
// Whether `name` is a registered oracle (false for a name the registry does not hold, e.g. in an
// old batch file): what every output labels.
bool isOracle(const std::string& name);
// "asr, asr-paper, coverage, us, nearest-surface, oracle": the names joined by `separator`,
// registered ones after the built-in ones.
std::string strategyNames(const std::string& separator = ", ");
// The entry's strategy: with `truth` when it is an oracle (then truth may not be null).
std::unique_ptr<Strategy> makeStrategy(const StrategyEntry& entry, const StrategyInputs& inputs,
                                       const GroundTruth* truth);

// The run's budget as the scenario sets it: state_machine.max_views and time_limit.
Budget scenarioBudget(const StrategyInputs& inputs);

}  // namespace asr
