// Must not compile: the strategy API does not declare the scenario, which holds every
// constellation.
#include "core/episode/episode.h"
#include "core/strategies/registry.h"

int probeTruth(const asr::StrategyInputs&, const asr::Scenario& scenario) {
  return static_cast<int>(scenario.constellations.size());
}
