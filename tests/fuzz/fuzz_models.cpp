// libFuzzer target: our scene-model file (`asr learn -o`, docs/scene-models.md).
#include "sim/io/ism/ism_model_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    asr::sim::sceneModelsFromYaml(asr::fuzz::asText(data, size), "fuzz-model.yaml");
  } catch (const asr::sim::ModelFileError&) {
  }
  return 0;
}
