#pragma once
// The JSON form of an NBV result for `asr nbv --json` (docs/nbv.md, "Command line"): keys
// view, objects, configuration, utility, costs, reward, candidates_rated, iterations and, when
// a median time is given, timing.median_ms. Angles in degrees, lengths in metres.

#include <optional>
#include <string>

#include "core/nbv/nbv_estimator.h"

namespace asr::sim {

std::string nbvResultJson(const nbv::NbvProblem& problem, const nbv::NbvResult& result,
                          std::optional<double> median_ms);

}  // namespace asr::sim
