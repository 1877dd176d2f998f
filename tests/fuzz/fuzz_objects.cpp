// libFuzzer target: the objects file of `asr recognize` / `asr predict` (it reads a path).
#include "sim/io/ism/objects_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    asr::sim::loadObjectsFile(asr::fuzz::asFile(data, size, "-objects.yaml"));
  } catch (const asr::sim::ScenarioError&) {
  }
  return 0;
}
