// Every file in tests/data/scenarios/bad/ is one class of bad input. Its comments say which
// diagnostics it must produce: "# expect: KEY.PATH | WORD" for a diagnostic on that line, or
// "# expect line N: KEY.PATH | WORD" for one on line N ("-" stands for the empty key path). The
// loader must report exactly those: each at its line and key path with WORD in its message.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "sim/io/scenario/scenario_loader.h"

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

struct Expectation {
  int line;
  std::string key_path;
  std::string word;
};

std::vector<Expectation> readExpectations(const fs::path& file) {
  static const std::regex pattern(R"(#\s*expect(?: line (\d+))?:\s*(\S+)\s*\|\s*(.*\S)\s*$)");
  std::vector<Expectation> expectations;
  std::ifstream in(file);
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    std::smatch m;
    if (!std::regex_search(text, m, pattern)) continue;
    expectations.push_back(Expectation{m[1].matched ? std::stoi(m[1].str()) : line,
                                       m[2].str() == "-" ? "" : m[2].str(), m[3].str()});
  }
  return expectations;
}

std::vector<fs::path> badFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(ASR_TEST_DATA_DIR) / "scenarios/bad"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ScenarioBadFiles, ThereIsOneFilePerErrorClass) { EXPECT_GE(badFiles().size(), 30u); }

TEST(ScenarioBadFiles, EachFileReportsExactlyItsExpectedDiagnostics) {
  for (const fs::path& file : badFiles()) {
    SCOPED_TRACE(file.filename().string());
    const std::vector<Expectation> expected = readExpectations(file);
    ASSERT_FALSE(expected.empty()) << "no '# expect' comment in the fixture";
    std::vector<Diagnostic> got;
    try {
      loadScenario(file.string());
      ADD_FAILURE() << "loaded without error";
      continue;
    } catch (const ScenarioError& e) {
      got = e.diagnostics();
    }
    for (const Expectation& x : expected) {
      bool found = false;
      for (const Diagnostic& d : got)
        found = found || (d.line == x.line && d.key_path == x.key_path &&
                          d.message.find(x.word) != std::string::npos);
      EXPECT_TRUE(found) << "expected line " << x.line << ", key '" << x.key_path
                         << "', message with '" << x.word << "'";
    }
    std::string all;
    for (const Diagnostic& d : got) all += "\n  " + d.str();
    EXPECT_EQ(got.size(), expected.size()) << "diagnostics:" << all;
    for (const Diagnostic& d : got) EXPECT_EQ(d.file, file.string());
  }
}

}  // namespace
}  // namespace asr::sim
