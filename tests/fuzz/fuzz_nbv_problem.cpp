// libFuzzer target: the NBV problem file of `asr nbv` (docs/nbv.md, "Problem file").
#include "sim/io/nbv/nbv_problem_file.h"
#include "sim/io/yaml/diagnostic.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    asr::sim::parseNbvProblem(asr::fuzz::asText(data, size), "fuzz-problem.yaml");
  } catch (const asr::sim::ScenarioError&) {
  }
  return 0;
}
