#include "sim/figures/recorded_run.h"

#include <stdexcept>
#include <string>

namespace asr::sim {

RecordedRun recordRun(const Scenario& s, int number, const ism::SceneModelSet& models,
                      const std::string& strategy, std::uint64_t seed, MeshLibrary& meshes) {
  const Constellation* c = s.findConstellation(number);
  if (c == nullptr) {
    throw std::invalid_argument(s.name + " has no constellation " + std::to_string(number));
  }
  RecordedRun run;
  run.scenario = &s;
  run.constellation = c;
  run.strategy = strategy;
  AsrCallbacks callbacks;
  callbacks.on_step = [&run](const StepRecord& step) { run.steps.push_back(step); };
  run.world = buildRunWorld(s, *c, meshes);
  run.report = runSearch(s, *c, models, strategy, seed, run.world, meshes, callbacks);
  return run;
}

}  // namespace asr::sim
