#pragma once
// Diagnostics for YAML input files (docs/scenario-format.md, "Error messages"): each names the
// file, the 1-based line and column, the key path (e.g. `constellations[0].objects[2].position`)
// and a short message. Loaders collect them and throw one ScenarioError at the end.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/mark.h>

#include "sim/io/yaml/diagnostic.h"

namespace asr::sim {

// Collects the diagnostics of one file.
class DiagnosticSink {
 public:
  explicit DiagnosticSink(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  // At a yaml-cpp mark (0-based; a null mark gives line 0).
  void error(const YAML::Mark& mark, const std::string& key_path, const std::string& message);
  void errorAtLine(int line, int column, const std::string& key_path, const std::string& message);

  bool empty() const { return diagnostics_.empty(); }
  // Whether a diagnostic was given for exactly this key path.
  bool reported(const std::string& key_path) const;
  std::size_t size() const { return diagnostics_.size(); }
  // The diagnostics sorted by position (stable: equal positions keep their order).
  std::vector<Diagnostic> sorted() const;
  // Throws ScenarioError with the diagnostics sorted by position, if there are any.
  void throwIfAny() const;

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

// Key paths: `parent.key` and `parent[index]`; an empty parent is the document root.
std::string childKeyPath(const std::string& parent, const std::string& key);
std::string indexKeyPath(const std::string& parent, std::size_t index);

// Levenshtein distance (insertions, deletions, substitutions), case-sensitive.
std::size_t editDistance(const std::string& a, const std::string& b);

// The candidate closest to `word` by edit distance, if it is close enough to be a likely typo
// (distance at most max(2, candidate length / 3) and smaller than the candidate's length).
std::optional<std::string> closestMatch(const std::string& word,
                                        const std::vector<std::string>& candidates);

// "; did you mean 'x'?" for a close candidate, else "" (or, with list_all, the valid choices).
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates,
                       bool list_all = false);

}  // namespace asr::sim
