#include "sim/io/yaml/diagnostic.h"

namespace asr::sim {

std::string Diagnostic::str() const {
  std::string s = file;
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
    s += ':';
    s += std::to_string(column);
  }
  s += ": ";
  if (!key_path.empty()) s += key_path + ": ";
  return s + message;
}

std::string diagnosticLines(const std::vector<Diagnostic>& diagnostics) {
  std::string s;
  for (const auto& d : diagnostics) {
    if (!s.empty()) s += "\n";
    s += d.str();
  }
  return s;
}

ScenarioError::ScenarioError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(diagnosticLines(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace asr::sim
