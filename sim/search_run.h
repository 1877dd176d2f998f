#pragma once
// One search run in simulation, the same for `asr run`, `asr evaluate`, `asr experiments`,
// `asr figures` and the view-count regression tests: a fresh simulated robot at the
// constellation's start, an episode (core/episode/episode.h) with the strategy's budget, and a
// strategy of the registry (core/strategies/registry.h) driven through it.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/asr/asr_loop.h"
#include "core/asr/asr_parameters.h"
#include "core/asr/uninformed_search_params.h"
#include "core/episode/episode.h"
#include "core/episode/ground_truth.h"
#include "core/episode/run_report.h"
#include "core/ism/ism_model.h"
#include "core/nbv/nbv_parameters.h"
#include "core/scenario/scenario.h"
#include "core/strategies/registry.h"
#include "sim/assets/mesh_loader.h"
#include "sim/robot/run_world.h"

namespace asr::sim {

// Settings of one run that replace the scenario's (`asr run`, `asr experiments` options).
struct SearchOverrides {
  // The NBV reward form (docs/nbv.md, "Choosing the aggregation"); unset: NbvParameters' default.
  std::optional<nbv::Aggregation> aggregation;
};

// The simulated robot's noise draws come from their own generator, seeded apart from the loop's.
std::uint64_t robotSeed(std::uint64_t seed);

// The parameters a run uses: those of s (asrParametersOf(s)) changed by `overrides`.
AsrParameters searchParameters(const Scenario& s, const SearchOverrides& overrides);

// The constellation's objects where they stand, by the catalogue's ids: the episode's ground
// truth (for oracle strategies and scores).
GroundTruth groundTruthOf(const Constellation& c, const IdentityCatalogue& catalogue);

// One run's episode, built as runSearch builds it (docs/python.md, "Episodes"): the run's
// catalogue, a fresh simulated robot at the constellation's start (its noise seeded by
// robotSeed(seed)), the ground truth, the strategy inputs and an episode with the budget of the
// strategy `budget_of` (a registry name). The scenario, constellation, models and meshes must
// outlive it. Throws std::invalid_argument for an unknown strategy name.
class SearchEpisode {
 public:
  SearchEpisode(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                const std::string& budget_of, std::uint64_t seed,
                std::shared_ptr<const RunWorld> world, MeshLibrary& meshes,
                const AsrCallbacks& callbacks = {}, const UninformedSearchParams& us_params = {},
                const SearchOverrides& overrides = {});
  ~SearchEpisode();

  Episode& episode() { return *episode_; }
  const Episode& episode() const { return *episode_; }
  const StrategyInputs& inputs() const { return inputs_; }
  const GroundTruth& truth() const { return truth_; }
  // The registry's strategy `name` for this episode (an oracle gets the ground truth).
  std::unique_ptr<Strategy> makeStrategy(const std::string& name) const;
  // Drives `strategy` until the episode ends (runEpisode) and reports it, scored.
  RunReport drive(Strategy& strategy, const std::function<void()>& before_action = {});
  // The report of the ended episode with `log`, scored against the ground truth, with the
  // share of the surfaces its views saw.
  RunReport report(const StrategyLog& log, double wall_s) const;

 private:
  // `report` of the ended episode with its score and the share of the surfaces its views saw.
  RunReport scored(RunReport report) const;

  const Scenario& scenario_;
  UninformedSearchParams us_params_;
  std::shared_ptr<const IdentityCatalogue> catalogue_;
  StrategyInputs inputs_;
  std::unique_ptr<RobotInterface> robot_;
  GroundTruth truth_;
  std::unique_ptr<Episode> episode_;
};

// Runs the registry's strategy `strategy` (a name; std::invalid_argument for an unknown one) in
// constellation `c` of `s` with scene models `models` (learnt from s) and searchParameters(s,
// overrides), every random draw from `seed` (the strategy's and, through robotSeed, the
// robot's), in `world` (buildRunWorld(s, c, meshes)). The tour's planning uses `us_params`.
// `callbacks` observe the strategy (step records come from the ASR strategies alone).
RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    const std::string& strategy, std::uint64_t seed,
                    std::shared_ptr<const RunWorld> world, MeshLibrary& meshes,
                    const AsrCallbacks& callbacks = {},
                    const UninformedSearchParams& us_params = {},
                    const SearchOverrides& overrides = {});
// The same in a world built for the run alone.
RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    const std::string& strategy, std::uint64_t seed, MeshLibrary& meshes,
                    const AsrCallbacks& callbacks = {},
                    const UninformedSearchParams& us_params = {},
                    const SearchOverrides& overrides = {});

}  // namespace asr::sim
