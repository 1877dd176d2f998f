#include "sim/search_run.h"

#include <stdexcept>
#include <utility>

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

AsrParameters searchParameters(const Scenario& s, const SearchOverrides& overrides) {
  AsrParameters params(s);
  if (overrides.aggregation) params.nbv.aggregation = *overrides.aggregation;
  if (overrides.paper_loop) params.usePapersLoop();
  return params;
}

RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    Strategy strategy, std::uint64_t seed, MeshLibrary& meshes,
                    const AsrCallbacks& callbacks, const UninformedSearchParams& us_params,
                    const SearchOverrides& overrides) {
  return runSearch(s, c, models, strategy, seed, buildRunWorld(s, c, meshes), meshes, callbacks,
                   us_params, overrides);
}

RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    Strategy strategy, std::uint64_t seed, std::shared_ptr<const RunWorld> world,
                    MeshLibrary& meshes, const AsrCallbacks& callbacks,
                    const UninformedSearchParams& us_params, const SearchOverrides& overrides) {
  const AsrParameters params = searchParameters(s, overrides);
  // The run's identities, from the scenario and its models: the robot's detections, the loop's
  // ids and the report's names all come from this one catalogue.
  const auto catalogue = std::make_shared<const IdentityCatalogue>(s, models, c);
  SimulatedRobot robot(s, c, std::move(world), catalogue, meshes, robotSeed(seed));
  if (strategy == Strategy::Asr)
    return runAsr(robot, catalogue, s, models, params, seed, callbacks);
  return runUninformedSearch(robot, catalogue, s, models, params, us_params,
                             callbacks.on_transition);
}

}  // namespace asr::sim
