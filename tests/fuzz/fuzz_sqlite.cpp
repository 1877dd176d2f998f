// libFuzzer target: the original's sqlite files (recordings and models) from arbitrary bytes, a
// corrupt or hostile database included. RecordingError is the reader's own answer.
#include <string>
#include <vector>

#include "sim/io/ism/ism_sqlite.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = asr::fuzz::asFile(data, size, "-recording.sqlite");
  try {
    asr::sim::loadIsmModels(path);
  } catch (const asr::sim::RecordingError&) {
  }
  try {
    std::vector<std::string> types, ids;
    asr::sim::loadRecordings(path, types, ids);
  } catch (const asr::sim::RecordingError&) {
  }
  return 0;
}
