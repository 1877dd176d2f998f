#pragma once
// Strategies written in Python (docs/python.md, "Writing a strategy"): the context a strategy is
// made with, and the adapter that lets the C++ episode drive a Python object through the
// strategy seam (core/episode/strategy.h), wherever a built-in strategy runs.

#include <memory>
#include <optional>

#include "core/asr/surface_coverage.h"
#include "core/ism/recognizer.h"
#include "core/strategies/registry.h"
#include "python/bindings/episode_types.h"

namespace asr::python {

// What a Python strategy is made from: the run's StrategyInputs (no ground truth) and helpers
// on them. Valid while the strategy it was made for lives; after that every read raises.
struct ContextState {
  explicit ContextState(const StrategyInputs& in);
  StrategyInputs inputs;
  SurfaceTargets targets;
  ism::Recognizer recognizer;
  std::optional<OccupancyGrid> free;  // the episode's map inflated by the robot's radius
  bool alive = true;
};

struct StrategyContext {
  std::shared_ptr<ContextState> state;
  ContextState& get() const;  // RuntimeError once the strategy's run is over
};

// Drives a Python object with next(episode) and answer_so_far() (and optionally log()). Every
// call takes the GIL; an exception the object raises propagates (with its traceback) through
// the episode to whoever drives it.
class PyStrategy : public Strategy {
 public:
  PyStrategy(py::object instance, std::shared_ptr<ContextState> context,
             std::shared_ptr<const IdentityCatalogue> catalogue);
  ~PyStrategy() override;
  Action next(const Episode& episode) override;
  Answer answerSoFar() const override;

 private:
  py::object instance_;
  std::shared_ptr<ContextState> context_;
  std::shared_ptr<const IdentityCatalogue> catalogue_;
};

// The adapter for `strategy`: a class (or any callable taking a StrategyContext) is made with
// the context of `inputs`; an object with next() is used as it is. Takes the GIL.
std::unique_ptr<Strategy> pythonStrategy(const py::object& strategy, const StrategyInputs& inputs);

}  // namespace asr::python
