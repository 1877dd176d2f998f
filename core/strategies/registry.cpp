#include "core/strategies/registry.h"

#include <deque>
#include <mutex>
#include <stdexcept>

#include "core/asr/asr_strategy.h"
#include "core/asr/uninformed_search.h"

namespace asr {

// The factories, each defined beside its strategy.
std::unique_ptr<Strategy> makeNearestSurface(const StrategyInputs& in, const GroundTruth* truth);
std::unique_ptr<Strategy> makeOracle(const StrategyInputs& in, const GroundTruth* truth);
std::unique_ptr<Strategy> makeCoverage(const StrategyInputs& in, const GroundTruth* truth);

namespace {

std::unique_ptr<Strategy> makeAsr(const StrategyInputs& in, const GroundTruth*) {
  return std::make_unique<AsrStrategy>(in.catalogue, in.world, in.models, in.params, in.seed,
                                       in.callbacks, in.detector);
}

std::unique_ptr<Strategy> makeAsrPaper(const StrategyInputs& in, const GroundTruth*) {
  AsrParameters params = in.params;
  params.usePapersLoop();
  return std::make_unique<AsrStrategy>(in.catalogue, in.world, in.models, params, in.seed,
                                       in.callbacks, in.detector);
}

std::unique_ptr<Strategy> makeUs(const StrategyInputs& in, const GroundTruth*) {
  return std::make_unique<UninformedSearchStrategy>(in.catalogue, in.world, in.models, in.params,
                                                    in.us, in.callbacks.on_transition);
}

Budget usBudgetOf(const StrategyInputs& in) { return usBudget(in.params, in.us); }

// Strategies registered at run time: a deque keeps every entry where it is, so a reference
// findStrategy returned stays valid after later registrations (a replaced entry is shadowed,
// not freed).
struct Registered {
  std::mutex mutex;
  std::deque<StrategyEntry> entries;  // newest last; a name's newest entry wins
};

Registered& registered() {
  static Registered r;
  return r;
}

const StrategyEntry* builtIn(const std::string& name) {
  for (const StrategyEntry& e : strategyRegistry())
    if (name == e.name) return &e;
  return nullptr;
}

// The newest registered entry named `name`; the caller holds the mutex.
const StrategyEntry* registeredEntry(const Registered& r, const std::string& name) {
  for (auto it = r.entries.rbegin(); it != r.entries.rend(); ++it)
    if (it->name == name) return &*it;
  return nullptr;
}

}  // namespace

Budget scenarioBudget(const StrategyInputs& in) { return asrBudget(in.params); }

const std::vector<StrategyEntry>& strategyRegistry() {
  static const std::vector<StrategyEntry> entries{
      {"asr",
       "Active Scene Recognition: the hierarchical state machine with relational NBV search, "
       "widened predictions and direct search of uncovered surfaces (paper Fig. 1, and past it)",
       false, &makeAsr, &scenarioBudget},
      {"asr-paper",
       "ASR as the paper's loop (Sec. VI, Algorithms 1-3): no search past the paper, the mean "
       "reward, Algorithm 3's costs, halved areas down to a stop threshold, updateSet(V_N)",
       false, &makeAsrPaper, &scenarioBudget},
      {"coverage",
       "the strong relation-free baseline: the fewest single views that see every support "
       "surface (any size) from all sides, as a nearest-neighbour + 2-opt tour, every missing "
       "type detected at each",
       false, &makeCoverage, &scenarioBudget},
      {"us",
       "the paper's uninformed baseline (Sec. VII-D): a fixed tour of grid positions, turning "
       "through every PTU view that sees a surface at each, every missing type detected at "
       "every view (its own 1000-view cap); weak by design, not the strongest relation-free "
       "search",
       false, &makeUs, &usBudgetOf},
      {"nearest-surface",
       "example strategy: look at the nearest support-surface point no view has covered yet, "
       "no relations",
       false, &makeNearestSurface, &scenarioBudget},
      {"oracle",
       "a lower bound, not a competitor: sees the ground truth and makes the cheapest tour of "
       "looks (set cover and tour together) that detects every present object of the scenes",
       true, &makeOracle, &scenarioBudget},
  };
  return entries;
}

void registerStrategy(StrategyEntry entry) {
  if (entry.name.empty()) throw std::invalid_argument("a strategy needs a name");
  if (builtIn(entry.name))
    throw std::invalid_argument("strategy '" + entry.name + "' is built in; choose another name");
  if (!entry.make || !entry.budget)
    throw std::invalid_argument("strategy '" + entry.name + "' needs a factory and a budget rule");
  Registered& r = registered();
  const std::lock_guard lock(r.mutex);
  r.entries.push_back(std::move(entry));
}

const StrategyEntry& findStrategy(const std::string& name) {
  if (const StrategyEntry* e = builtIn(name)) return *e;
  {
    Registered& r = registered();
    const std::lock_guard lock(r.mutex);
    if (const StrategyEntry* e = registeredEntry(r, name)) return *e;
  }
  throw std::invalid_argument("unknown strategy '" + name + "' (expected one of " +
                              strategyNames() + ")");
}

bool isOracle(const std::string& name) {
  if (const StrategyEntry* e = builtIn(name)) return e->oracle;
  Registered& r = registered();
  const std::lock_guard lock(r.mutex);
  const StrategyEntry* e = registeredEntry(r, name);
  return e != nullptr && e->oracle;
}

std::string strategyNames(const std::string& separator) {
  std::string out;
  for (const StrategyEntry& e : strategyRegistry()) out += (out.empty() ? "" : separator) + e.name;
  Registered& r = registered();
  const std::lock_guard lock(r.mutex);
  for (const StrategyEntry& e : r.entries)
    if (registeredEntry(r, e.name) == &e) out += separator + e.name;
  return out;
}

std::unique_ptr<Strategy> makeStrategy(const StrategyEntry& entry, const StrategyInputs& inputs,
                                       const GroundTruth* truth) {
  if (entry.oracle && truth == nullptr)
    throw std::invalid_argument("strategy '" + entry.name +
                                "' is an oracle and needs the ground truth");
  return entry.make(inputs, entry.oracle ? truth : nullptr);
}

}  // namespace asr
