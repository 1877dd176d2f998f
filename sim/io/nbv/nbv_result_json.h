#pragma once
// The JSON form of an NBV result for `asr nbv --json` (docs/nbv.md, "Command line"): keys
// view, objects, configuration, utility, costs, reward, candidates_rated, iterations and, when
// timing is given, timing.median_ms (per estimation) and timing.index_ms (building the ViewIndex,
// once). Angles in degrees, lengths in metres.

#include <optional>
#include <string>

#include "core/nbv/nbv_estimator.h"

namespace asr::sim {

struct NbvTiming {
  double median_ms = 0;  // one estimation with the index built
  double index_ms = 0;   // building the index, once per sensor set-up
};

std::string nbvResultJson(const nbv::NbvProblem& problem, const nbv::NbvResult& result,
                          std::optional<NbvTiming> timing);

}  // namespace asr::sim
