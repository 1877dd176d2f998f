#include "sim/io/yaml/yaml_document.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace asr::sim {
namespace {

// True when the quoted scalar starting at `pos` has its closing quote before the end of text.
bool quotedScalarIsTerminated(const std::string& text, std::size_t pos) {
  const char quote = text[pos];
  for (std::size_t i = pos + 1; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;  // skip the escaped character
    } else if (text[i] == quote) {
      if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
        ++i;  // '' is an escaped single quote
      } else {
        return true;
      }
    }
  }
  return false;
}

// Follows the parser's events, keeping the key path of the current node and, per open
// mapping, the scalar keys seen so far with their marks.
class DocumentChecker : public YAML::EventHandler {
 public:
  DocumentChecker(const std::string& text, DiagnosticSink& sink) : text_(text), sink_(sink) {}

  const YAML::Mark& documentStart() const { return document_start_; }
  const std::string& currentPath() const { return current_path_; }
  bool sawUnterminatedString() const { return unterminated_string_; }

  void OnDocumentStart(const YAML::Mark& mark) override { document_start_ = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { beginNode(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { beginNode(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                const std::string& value) override {
    beginNode(mark, &value);
    if (tag == "!" && mark.pos >= 0 && static_cast<std::size_t>(mark.pos) < text_.size()) {
      const char c = text_[static_cast<std::size_t>(mark.pos)];
      if ((c == '"' || c == '\'') &&
          !quotedScalarIsTerminated(text_, static_cast<std::size_t>(mark.pos))) {
        unterminated_string_ = true;
        sink_.error(mark, current_path_, "unterminated quoted string (the file may be cut short)");
      }
    }
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    beginNode(mark, nullptr);
    frames_.push_back(Frame{false, current_path_, true, 0, {}, {}});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    beginNode(mark, nullptr);
    frames_.push_back(Frame{true, current_path_, true, 0, {}, {}});
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool is_map;
    std::string path;
    bool expect_key = true;
    std::size_t index = 0;
    std::string key;                         // the current key of a mapping
    std::map<std::string, YAML::Mark> keys;  // scalar keys seen, with their first marks
  };

  // Called for every node (scalar, null, alias, collection) before its content.
  void beginNode(const YAML::Mark& mark, const std::string* scalar) {
    if (frames_.empty()) {
      current_path_.clear();
      return;
    }
    Frame& top = frames_.back();
    if (!top.is_map) {
      current_path_ = indexKeyPath(top.path, top.index++);
      return;
    }
    if (!top.expect_key) {
      top.expect_key = true;
      current_path_ = childKeyPath(top.path, top.key);
      return;
    }
    top.expect_key = false;
    top.key = scalar ? *scalar : "?";
    current_path_ = childKeyPath(top.path, top.key);
    if (!scalar) return;
    const auto [it, inserted] = top.keys.emplace(*scalar, mark);
    if (!inserted)
      sink_.error(mark, current_path_,
                  "duplicate key '" + *scalar + "' (first given on line " +
                      std::to_string(it->second.line + 1) + ")");
  }

  const std::string& text_;
  DiagnosticSink& sink_;
  std::vector<Frame> frames_;
  std::string current_path_;
  YAML::Mark document_start_ = YAML::Mark::null_mark();
  bool unterminated_string_ = false;
};

}  // namespace

std::optional<std::string> readInputFile(const std::string& path, const InputKind& kind,
                                         DiagnosticSink& sink) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    sink.errorAtLine(0, 0, "", "is a directory, not " + kind.name);
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink.errorAtLine(0, 0, "", "cannot open the file");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    sink.errorAtLine(0, 0, "", "cannot read the file");
    return std::nullopt;
  }
  return text.str();
}

std::optional<YAML::Node> parseYamlDocument(const std::string& text, const InputKind& kind,
                                            DiagnosticSink& sink) {
  const std::string empty = "the file is empty (expected " + kind.expected + ")";
  DocumentChecker checker(text, sink);
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    if (!parser.HandleNextDocument(checker)) {
      sink.errorAtLine(1, 1, "", empty);
      return std::nullopt;
    }
    if (parser.HandleNextDocument(checker))
      sink.error(checker.documentStart(), "",
                 "a second YAML document ('---'); " + kind.name + " holds exactly one");
  } catch (const YAML::ParserException& e) {
    // After a syntax error yaml-cpp may emit made-up events (e.g. complex keys, "?"); the path
    // up to the first of them is where the parser really was.
    std::string path = checker.currentPath();
    if (const auto bogus = path.find(".?"); bogus != std::string::npos) path.resize(bogus);
    const std::size_t content_end = text.find_last_not_of(" \t\r\n");
    const bool at_end = content_end == std::string::npos ||
                        (e.mark.pos >= 0 && static_cast<std::size_t>(e.mark.pos) > content_end);
    sink.error(e.mark, path,
               "YAML syntax error: " + e.msg + (at_end ? " (the file may be cut short)" : ""));
    return std::nullopt;
  }
  // Everything after an unterminated quote was swallowed into the string: checking the rest of
  // the document would only report consequences of that one error.
  if (checker.sawUnterminatedString()) return std::nullopt;
  YAML::Node document = YAML::Load(text);  // the same parser already accepted this text
  if (document.IsNull()) {
    sink.errorAtLine(1, 1, "", empty);
    return std::nullopt;
  }
  return document;
}

std::optional<YAML::Node> loadYamlDocument(const std::string& path, const InputKind& kind,
                                           DiagnosticSink& sink) {
  const auto text = readInputFile(path, kind, sink);
  if (!text) return std::nullopt;
  return parseYamlDocument(*text, kind, sink);
}

}  // namespace asr::sim
