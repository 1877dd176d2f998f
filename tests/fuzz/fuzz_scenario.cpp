// libFuzzer target: the scenario loader on arbitrary text. Its own error (ScenarioError, with
// file, line and key) is the expected answer to bad input; anything else is a finding.
#include "sim/io/scenario/scenario_loader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    asr::sim::loadScenarioFromString(asr::fuzz::asText(data, size), "/nonexistent/fuzz.yaml");
  } catch (const asr::sim::ScenarioError&) {
  }
  return 0;
}
