#pragma once
// Writing output files so that a failure never leaves a half-written file behind.

#include <string>

namespace asr::sim {

// Writes `content` to `path` through a temporary file in the same folder and a rename.
// Throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace asr::sim
