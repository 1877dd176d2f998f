#pragma once
// Runs of the shipped scenarios with the simulated robot, in-process, for the regression tests:
// each scenario loaded and its scene models learnt once per test process.

#include <cstdint>
#include <string>

#include "core/episode/run_report.h"

namespace asr::regression {

// Runs `strategy` ("asr" | "us") in constellation `constellation` of scenarios/<scenario>.yaml.
RunReport runScenario(const std::string& scenario, int constellation, const std::string& strategy,
                      std::uint64_t seed);

}  // namespace asr::regression
