#pragma once
// The keys of a validate()'s errors, in order: what the parameter tests compare.

#include <string>
#include <vector>

#include "core/common/parameter_check.h"

namespace asr::testing {

inline std::vector<std::string> errorKeys(const ParameterErrors& errors) {
  std::vector<std::string> keys;
  for (const ParameterError& e : errors) keys.push_back(e.key);
  return keys;
}

}  // namespace asr::testing
