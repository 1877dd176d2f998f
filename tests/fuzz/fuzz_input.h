#pragma once
// Helpers of the libFuzzer targets (docs/reliability.md): the input as text, or as a file for
// the readers that take a path (one file per process, rewritten for every input).

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include <unistd.h>

namespace asr::fuzz {

inline std::string asText(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Writes the input to /tmp/asr-fuzz-<pid><suffix> and returns the path.
inline std::string asFile(const std::uint8_t* data, std::size_t size, const std::string& suffix) {
  const std::string path = "/tmp/asr-fuzz-" + std::to_string(::getpid()) + suffix;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace asr::fuzz
