// Must not compile: the strategy API does not declare the constellation, where the true object
// poses are (core/scenario/scenario.h).
#include "core/episode/episode.h"
#include "core/strategies/registry.h"

int probeTruth(const asr::StrategyInputs&, const asr::Constellation& truth) {
  return static_cast<int>(truth.objects.size());
}
