#pragma once
// One search run in simulation, the same for `asr run`, `asr experiments` and the view-count
// regression tests: a fresh simulated robot at the constellation's start, then the ASR loop
// (core/asr/asr_loop.h) or the uninformed search (core/asr/uninformed_search.h).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/asr/asr_loop.h"
#include "core/asr/asr_parameters.h"
#include "core/asr/run_report.h"
#include "core/asr/uninformed_tour.h"
#include "core/ism/ism_model.h"
#include "core/nbv/nbv_parameters.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/robot/run_world.h"

namespace asr::sim {

enum class Strategy { Asr, Us };

// "asr" | "us"; throws std::invalid_argument for anything else.
Strategy parseStrategy(const std::string& name);
const char* toString(Strategy strategy);

// Settings of one run that replace the scenario's (`asr run`, `asr experiments` options).
struct SearchOverrides {
  // The NBV reward form (docs/nbv.md, "Choosing the aggregation"); unset: NbvParameters' default.
  std::optional<nbv::Aggregation> aggregation;
  // The paper's loop (docs/asr-loop.md, "A search that does not give up"): no direct search, no
  // widened predictions, poses kept where predicted.
  bool paper_loop = false;
};

// The simulated robot's noise draws come from their own generator, seeded apart from the loop's.
std::uint64_t robotSeed(std::uint64_t seed);

// The parameters a run uses: those of s (AsrParameters(s)) changed by `overrides`.
AsrParameters searchParameters(const Scenario& s, const SearchOverrides& overrides);

// Runs `strategy` in constellation `c` of `s` with scene models `models` (learnt from s) and
// searchParameters(s, overrides), every random draw from `seed` (the loop's generator and,
// through robotSeed, the robot's), in `world` (buildRunWorld(s, c, meshes)). US uses
// `us_params`. `callbacks.on_step` is ASR only.
RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    Strategy strategy, std::uint64_t seed, std::shared_ptr<const RunWorld> world,
                    MeshLibrary& meshes, const AsrCallbacks& callbacks = {},
                    const UninformedSearchParams& us_params = {},
                    const SearchOverrides& overrides = {});
// The same in a world built for the run alone.
RunReport runSearch(const Scenario& s, const Constellation& c, const ism::SceneModelSet& models,
                    Strategy strategy, std::uint64_t seed, MeshLibrary& meshes,
                    const AsrCallbacks& callbacks = {},
                    const UninformedSearchParams& us_params = {},
                    const SearchOverrides& overrides = {});

}  // namespace asr::sim
