#pragma once
// Active Scene Recognition as a strategy (paper Sec. VI-A/B, Fig. 1; docs/strategies.md): the
// state machine of core/asr/state_machine.h, run one action at a time. next() runs states until
// one needs the robot (the first detection, MOVE_TO_VIEW with the OBJECT_DETECTION after it, or
// DIRECT_SEARCH's move and detection) and returns that look; the next call finishes those states
// with the look's result and goes on, until a terminal outcome stops it with its answer.

#include <cstdint>
#include <memory>
#include <optional>

#include "core/asr/asr_loop.h"
#include "core/asr/asr_parameters.h"
#include "core/asr/state_machine.h"
#include "core/episode/strategy.h"
#include "core/ism/ism_model.h"
#include "core/world/detector_model.h"
#include "core/world/known_world.h"

namespace asr {

struct AsrModel;
struct LoopContext;

class AsrStrategy : public Strategy {
 public:
  // `models` (one tree per scene) must outlive the strategy; `catalogue` is the episode's, made
  // from the scenario and `models`. Every random draw comes from one std::mt19937_64 seeded
  // with `seed`. Throws std::invalid_argument for models without a scene.
  AsrStrategy(std::shared_ptr<const IdentityCatalogue> catalogue, const KnownWorld& world,
              const ism::SceneModelSet& models, const AsrParameters& params, std::uint64_t seed,
              AsrCallbacks callbacks = {}, DetectorModel detector = {});
  ~AsrStrategy() override;

  // Throws std::logic_error if a state returns an outcome the table lacks, or after the stop.
  Action next(const Episode& episode) override;
  Answer answerSoFar() const override;
  StrategyLog log() const override;

 private:
  AsrParameters params_;
  AsrCallbacks callbacks_;
  DetectorModel detector_;
  std::unique_ptr<const AsrModel> model_;  // built once
  std::unique_ptr<LoopContext> ctx_;       // the run's changing state
  State state_ = State::ObjectDetection;
  bool started_ = false;
  bool looking_ = false;  // the action returned last was the look of state_
  bool stopped_ = false;

  // Logs the end of state_ with `outcome`; returns the stop when it ends the run, else moves
  // state_ on.
  std::optional<Action> transit(Outcome outcome);
  // Finishes the look state_ asked for with its result; returns the stop when it ends the run.
  std::optional<Action> finishLook(const LookResult& look);
};

}  // namespace asr
