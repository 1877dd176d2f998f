#pragma once
// Base64 (RFC 4648, with padding): how the replay page carries three.js as data: URLs.

#include <string>

namespace asr::sim {

std::string base64(const std::string& bytes);

}  // namespace asr::sim
