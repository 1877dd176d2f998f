// Compiles: a strategy written against the strategy API alone (core/strategies/registry.h and
// core/episode/episode.h). The probes beside it prove that the same API reaches no ground truth.
#include "core/episode/episode.h"
#include "core/strategies/registry.h"

namespace {

class LookOnce : public asr::Strategy {
 public:
  asr::Action next(const asr::Episode& episode) override {
    if (episode.views() > 0) return asr::Action::stopWith(answerSoFar());
    return asr::Action::lookAt({std::nullopt, {asr::TypeId{0}}});
  }
  asr::Answer answerSoFar() const override { return {}; }
};

}  // namespace

std::unique_ptr<asr::Strategy> probeStrategy(const asr::StrategyInputs&) {
  return std::make_unique<LookOnce>();
}
