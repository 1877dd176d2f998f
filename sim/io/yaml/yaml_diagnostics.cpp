#include "sim/io/yaml/yaml_diagnostics.h"

#include <algorithm>
#include <numeric>

namespace asr::sim {

void DiagnosticSink::error(const YAML::Mark& mark, const std::string& key_path,
                           const std::string& message) {
  if (mark.is_null() || mark.line < 0)
    errorAtLine(0, 0, key_path, message);
  else
    errorAtLine(mark.line + 1, mark.column + 1, key_path, message);
}

void DiagnosticSink::errorAtLine(int line, int column, const std::string& key_path,
                                 const std::string& message) {
  diagnostics_.push_back(Diagnostic{file_, line, column, key_path, message});
}

bool DiagnosticSink::reported(const std::string& key_path) const {
  return std::any_of(diagnostics_.begin(), diagnostics_.end(),
                     [&](const Diagnostic& d) { return d.key_path == key_path; });
}

std::vector<Diagnostic> DiagnosticSink::sorted() const {
  std::vector<Diagnostic> sorted = diagnostics_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  return sorted;
}

void DiagnosticSink::throwIfAny() const {
  if (diagnostics_.empty()) return;
  throw ScenarioError(sorted());
}

std::string childKeyPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string indexKeyPath(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closestMatch(const std::string& word,
                                        const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(word, c);
    const std::size_t limit = std::max<std::size_t>(2, c.size() / 3);
    if (d > limit || d >= c.size()) continue;
    if (!best || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates,
                       bool list_all) {
  if (auto match = closestMatch(word, candidates)) return "; did you mean '" + *match + "'?";
  if (!list_all || candidates.empty()) return "";
  std::string s = " (expected one of: ";
  for (std::size_t i = 0; i < candidates.size(); ++i) s += (i ? ", " : "") + candidates[i];
  return s + ")";
}

}  // namespace asr::sim
