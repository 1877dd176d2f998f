#include "sim/io/yaml/yaml_diagnostics.h"

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

TEST(YamlDiagnostics, EditDistance) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("fovx", "fovx"), 0u);
  EXPECT_EQ(editDistance("fovxx", "fovx"), 1u);
  EXPECT_EQ(editDistance("tabel", "table"), 2u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
}

TEST(YamlDiagnostics, ClosestMatchSuggestsOnlyLikelyTypos) {
  const std::vector<std::string> keys = {"fovx", "fovy", "ncp", "fcp", "stereo_baseline"};
  EXPECT_EQ(closestMatch("fovxx", keys), "fovx");
  EXPECT_EQ(closestMatch("stereo_basline", keys), "stereo_baseline");
  EXPECT_EQ(closestMatch("zzzzzz", keys), std::nullopt);
  EXPECT_EQ(closestMatch("ab", {"x"}), std::nullopt);  // never replace a whole short word
}

TEST(YamlDiagnostics, DidYouMean) {
  EXPECT_EQ(didYouMean("simpel", {"simple", "apo"}), "; did you mean 'simple'?");
  EXPECT_EQ(didYouMean("quux", {"simple", "apo"}), "");
  EXPECT_EQ(didYouMean("quux", {"simple", "apo"}, true), " (expected one of: simple, apo)");
}

TEST(YamlDiagnostics, StrLeavesOutWhatIsNotKnown) {
  EXPECT_EQ((Diagnostic{"a.yaml", 3, 7, "robot.radius", "must be > 0"}).str(),
            "a.yaml:3:7: robot.radius: must be > 0");
  EXPECT_EQ((Diagnostic{"a.yaml", 1, 1, "", "the file is empty"}).str(),
            "a.yaml:1:1: the file is empty");
  EXPECT_EQ((Diagnostic{"a.yaml", 0, 0, "", "cannot open"}).str(), "a.yaml: cannot open");
}

TEST(YamlDiagnostics, SinkConvertsMarksAndSortsByPosition) {
  DiagnosticSink sink("f.yaml");
  YAML::Mark late;
  late.line = 9;
  late.column = 0;
  YAML::Mark early;
  early.line = 2;
  early.column = 4;
  sink.error(late, "b", "second");
  sink.error(early, "a", "first");
  sink.error(YAML::Mark::null_mark(), "", "no position");
  try {
    sink.throwIfAny();
    FAIL();
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u);
    EXPECT_EQ(e.diagnostics()[0].line, 0);
    EXPECT_EQ(e.diagnostics()[1].line, 3);
    EXPECT_EQ(e.diagnostics()[1].column, 5);
    EXPECT_EQ(e.diagnostics()[2].line, 10);
    EXPECT_EQ(std::string(e.what()),
              "f.yaml: no position\nf.yaml:3:5: a: first\nf.yaml:10:1: b: second");
  }
}

TEST(YamlDiagnostics, EmptySinkDoesNotThrow) {
  DiagnosticSink sink("f.yaml");
  EXPECT_NO_THROW(sink.throwIfAny());
}

TEST(YamlDiagnostics, KeyPaths) {
  EXPECT_EQ(childKeyPath("", "robot"), "robot");
  EXPECT_EQ(childKeyPath("robot", "ptu"), "robot.ptu");
  EXPECT_EQ(indexKeyPath(childKeyPath("", "constellations"), 2), "constellations[2]");
}

}  // namespace
}  // namespace asr::sim
