#pragma once
// printf-style formatting of the short texts in captions and figure titles.

#include <cstdio>
#include <string>

namespace asr::sim {

// The text printf would print for `fmt` and `args`, cut at 511 characters (captions are
// single lines).
template <class... Args>
std::string textf(const char* fmt, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

}  // namespace asr::sim
