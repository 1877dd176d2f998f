#pragma once
// Diagnostics for input files (docs/scenario-format.md, "Error messages"): each names the file,
// the 1-based line and column, the key path (e.g. `constellations[0].objects[2].position`) and a
// short message. Free of yaml-cpp, so app/ can report them.

#include <stdexcept>
#include <string>
#include <vector>

namespace asr::sim {

struct Diagnostic {
  std::string file;
  int line = 0;          // 1-based; 0 when the problem has no position (e.g. an unreadable file)
  int column = 0;        // 1-based; 0 with line 0
  std::string key_path;  // empty for the document as a whole
  std::string message;

  // "FILE:LINE:COLUMN: KEY.PATH: MESSAGE"; the position and the key path are left out when
  // there is none.
  std::string str() const;
};

// The diagnostics' str(), one per line (no newline after the last).
std::string diagnosticLines(const std::vector<Diagnostic>& diagnostics);

// Thrown by the loaders when the input has any problem; what() lists all diagnostics, one per
// line, in file order.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace asr::sim
