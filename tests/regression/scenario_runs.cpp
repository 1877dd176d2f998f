#include "tests/regression/scenario_runs.h"

#include <map>
#include <memory>
#include <stdexcept>

#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/scenario_checks.h"
#include "sim/search_run.h"

namespace asr::regression {
namespace {

struct LoadedScenario {
  sim::MeshLibrary meshes;
  Scenario scenario;
  ism::SceneModelSet models;
};

LoadedScenario& loaded(const std::string& name) {
  static std::map<std::string, std::unique_ptr<LoadedScenario>> cache;
  auto& entry = cache[name];
  if (!entry) {
    entry = std::make_unique<LoadedScenario>();
    entry->scenario = sim::loadCheckedScenario(
        std::string(ASR_SOURCE_DIR) + "/scenarios/" + name + ".yaml", entry->meshes);
    entry->models = sim::learnScenarioSceneModels(entry->scenario);
  }
  return *entry;
}

}  // namespace

RunReport runScenario(const std::string& scenario, int constellation, const std::string& strategy,
                      std::uint64_t seed) {
  LoadedScenario& l = loaded(scenario);
  const Constellation* c = l.scenario.findConstellation(constellation);
  if (c == nullptr)
    throw std::invalid_argument(scenario + " has no constellation " +
                                std::to_string(constellation));
  return sim::runSearch(l.scenario, *c, l.models, strategy, seed, l.meshes);
}

}  // namespace asr::regression
