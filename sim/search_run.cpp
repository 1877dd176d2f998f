#include "sim/search_run.h"

#include <stdexcept>

#include "core/asr/asr_parameters.h"
#include "core/asr/uninformed_search.h"
#include "sim/robot/simulated_robot.h"

namespace asr::sim {

Strategy parseStrategy(const std::string& name) {
  if (name == "asr") return Strategy::Asr;
  if (name == "us") return Strategy::Us;
  throw std::invalid_argument("unknown strategy '" + name + "' (expected asr or us)");
}

const char* toString(Strategy strategy) { return strategy == Strategy::Asr ? "asr" : "us"; }

std::uint64_t robotSeed(std::uint64_t seed) { return seed * 0x9E3779B97F4A7C15ULL + 1; }

RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    Strategy strategy, std::uint64_t seed, MeshLibrary& meshes,
                    const AsrCallbacks& callbacks, const UninformedSearchParams& us_params,
                    const SearchOverrides& overrides) {
  AsrParameters params(s);
  if (overrides.aggregation) params.nbv.aggregation = *overrides.aggregation;
  SimulatedRobot robot(s, c, meshes, robotSeed(seed));
  if (strategy == Strategy::Asr) return runAsr(robot, s, models, params, seed, callbacks);
  return runUninformedSearch(robot, s, models, params, us_params, callbacks.on_transition);
}

}  // namespace asr::sim
