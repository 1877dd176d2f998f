// Our scene model file (sim/io/ism/ism_model_file.h): bit-exact round trips and errors that name
// file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/ism/tree_builder.h"
#include "sim/io/ism/ism_model_file.h"
#include "sim/io/ism/ism_sqlite.h"

namespace asr::sim {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool sameQuat(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return sameBits(a.w(), b.w()) && sameBits(a.x(), b.x()) && sameBits(a.y(), b.y()) &&
         sameBits(a.z(), b.z());
}

void expectIdentical(const ism::SceneModelSet& a, const ism::SceneModelSet& b) {
  EXPECT_EQ(a.type_names, b.type_names);
  EXPECT_EQ(a.instance_ids, b.instance_ids);
  ASSERT_EQ(a.scenes.size(), b.scenes.size());
  for (std::size_t s = 0; s < a.scenes.size(); ++s) {
    const ism::IsmTree& ta = a.scenes[s];
    const ism::IsmTree& tb = b.scenes[s];
    EXPECT_EQ(ta.scene_name, tb.scene_name);
    EXPECT_EQ(ta.root, tb.root);
    EXPECT_EQ(ta.max_height, tb.max_height);
    ASSERT_EQ(ta.isms.size(), tb.isms.size());
    for (std::size_t i = 0; i < ta.isms.size(); ++i) {
      const ism::Ism& ia = ta.isms[i];
      const ism::Ism& ib = tb.isms[i];
      EXPECT_EQ(ia.name, ib.name);
      EXPECT_TRUE(sameBits(ia.expected_max_weight, ib.expected_max_weight));
      EXPECT_EQ(ia.reference_member, ib.reference_member);
      EXPECT_EQ(ia.parent, ib.parent);
      EXPECT_EQ(ia.children, ib.children);
      EXPECT_EQ(ia.height, ib.height);
      ASSERT_EQ(ia.members.size(), ib.members.size());
      for (std::size_t m = 0; m < ia.members.size(); ++m) {
        EXPECT_EQ(ia.members[m].object, ib.members[m].object);
        EXPECT_EQ(ia.members[m].child_ism, ib.members[m].child_ism);
        EXPECT_EQ(ia.members[m].vote_begin, ib.members[m].vote_begin);
        EXPECT_EQ(ia.members[m].vote_count, ib.members[m].vote_count);
      }
      ASSERT_EQ(ia.votes.size(), ib.votes.size());
      for (std::size_t v = 0; v < ia.votes.size(); ++v) {
        const ism::Vote& va = ia.votes[v];
        const ism::Vote& vb = ib.votes[v];
        ASSERT_TRUE(sameBits(va.radius, vb.radius) &&
                    sameQuat(va.objectToRefQuat, vb.objectToRefQuat) &&
                    sameQuat(va.objectToRefPoseQuat, vb.objectToRefPoseQuat) &&
                    sameQuat(va.refToObjectQuat, vb.refToObjectQuat) &&
                    sameQuat(va.refToObjectPoseQuat, vb.refToObjectPoseQuat) &&
                    va.trackIndex == vb.trackIndex)
            << "scene " << s << " ISM " << i << " vote " << v;
      }
    }
  }
}

// A learnt tree on random poses: two rigid pairs, the second wandering about the first.
ism::SceneModelSet learntModels() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ism::Demonstration demo;
  demo.scene_name = "random \"scene\"";
  for (int i = 0; i < 4; ++i) demo.tracks.push_back({i, i % 2, {}});
  for (int t = 0; t < 30; ++t) {
    const double phi = 2 * M_PI * t / 30;
    const Pose3 p0 =
        makePose({u(rng) * 1e-3, 0.1 * u(rng) * 1e-2, 0.75},
                 Eigen::Quaterniond(Eigen::AngleAxisd(
                     0.3 + 1e-3 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized())));
    const Pose3 p2 = makePose({2 * std::cos(phi), 2 * std::sin(phi), 0.8 + 0.01 * u(rng)},
                              Eigen::Quaterniond(Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ())));
    demo.tracks[0].poses.push_back(p0);
    demo.tracks[1].poses.push_back(
        p0 * makePose({0.2, 0.01 * u(rng), 0}, Eigen::Quaterniond::Identity()));
    demo.tracks[2].poses.push_back(p2);
    demo.tracks[3].poses.push_back(
        p2 * makePose({0.1, 0.3, 0.01 * u(rng)}, Eigen::Quaterniond::Identity()));
  }
  ism::SceneModelSet set;
  set.type_names = {"Cup", "Plate Deep", "marker_1", "ü"};
  set.instance_ids = {"011021054100", ""};
  ism::addSceneModel(set, ism::learnSceneModel(demo));
  ism::LearningParams flat;
  flat.mode = ism::LearningParams::Flat;
  demo.scene_name = "flat";
  ism::addSceneModel(set, ism::learnSceneModel(demo, flat));
  return set;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("asr_ism_model_file_" + name)).string();
}

TEST(IsmModelFileTest, RoundTripOfLearntTreesIsBitExact) {
  const ism::SceneModelSet models = learntModels();
  ASSERT_EQ(models.scenes[0].isms.size(), 3u);
  const std::string path = tempPath("learnt.yaml");
  writeSceneModels(models, path);
  const ism::SceneModelSet back = readSceneModels(path);
  expectIdentical(models, back);
  EXPECT_EQ(sceneModelsToYaml(back), sceneModelsToYaml(models));
  std::filesystem::remove(path);
}

TEST(IsmModelFileTest, RoundTripOfImportedStory1IsBitExact) {
  const std::string db = ASR_TEST_DATA_DIR "/asr-recordings/story_1/story_1.sqlite";
  const ism::SceneModelSet models = loadIsmModels(db);
  const std::string path = tempPath("story_1.yaml");
  writeSceneModels(models, path);
  expectIdentical(models, readSceneModels(path));
  std::filesystem::remove(path);
}

TEST(IsmModelFileTest, FileHasTheFormatKeyAndOneFlowSequencePerVote) {
  const ism::SceneModelSet models = learntModels();
  const std::string text = sceneModelsToYaml(models);
  EXPECT_NE(text.find("\nformat: asr-sim/scene-models/1\n"), std::string::npos);
  std::size_t votes = 0;
  for (const ism::IsmTree& tree : models.scenes)
    for (const ism::Ism& ism : tree.isms) votes += ism.votes.size();
  std::size_t lines = 0;
  for (std::size_t at = text.find("\n              - ["); at != std::string::npos;
       at = text.find("\n              - [", at + 1)) {
    const std::size_t end = text.find('\n', at + 1);
    const std::string line = text.substr(at + 1, end - at - 1);
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 17) << line;
    EXPECT_EQ(line.back(), ']');
    ++lines;
  }
  EXPECT_EQ(lines, votes);
}

// The error message of reading `text`, or "" if it is read fine.
std::string errorOf(const std::string& text) {
  try {
    sceneModelsFromYaml(text, "bad.yaml");
  } catch (const ModelFileError& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"(format: asr-sim/scene-models/1
type_names: ["Cup", "Box"]
instance_ids: ["0"]
scenes:
  - scene: s
    root: s
    isms:
      - name: s
        expected_max_weight: 2
        reference: 1
        members:
          - type: Cup
            instance: "0"
            votes:
              - [0.5, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0]
          - type: Box
            instance: "0"
            votes:
              - [0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0]
)";

std::string replaced(const std::string& what, const std::string& with) {
  std::string text = kGood;
  const auto at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  return text.replace(at, what.size(), with);
}

TEST(IsmModelFileTest, TheReferenceTextIsValid) {
  EXPECT_EQ(errorOf(kGood), "");
  const ism::SceneModelSet set = sceneModelsFromYaml(kGood, "good.yaml");
  ASSERT_EQ(set.scenes.size(), 1u);
  EXPECT_EQ(set.scenes[0].isms[0].reference_member, 1);
  EXPECT_EQ(set.scenes[0].isms[0].votes[0].radius, 0.5);
  EXPECT_EQ(set.scenes[0].isms[0].members[1].vote_begin, 1);
}

TEST(IsmModelFileTest, BadFilesGiveFileLineAndKey) {
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {replaced("asr-sim/scene-models/1", "asr-sim/scene-models/2"),
       "bad.yaml:1:9: format: unsupported format"},
      {replaced("type: Box", "type: Bx"),
       "bad.yaml:16:19: scenes[0].isms[0].members[1].type: type 'Bx' is not in type_names"},
      {replaced("reference: 1", "reference: 2"),
       "bad.yaml:10:20: scenes[0].isms[0].reference: member index 2 out of range"},
      {replaced("[0.5, 1, 0, 0, 0,", "[0.5, 1, 0, 0,"),
       "bad.yaml:15:17: scenes[0].isms[0].members[0].votes[0]: a vote has 18 entries"},
      {replaced("[0.5,", "[abc,"),
       "bad.yaml:15:18: scenes[0].isms[0].members[0].votes[0][0]: 'abc' is not a finite number"},
      {replaced("[0.5, 1, 0, 0, 0, 1", "[0.5, 1, 0, 0, 0, 2"),
       "bad.yaml:15:35: scenes[0].isms[0].members[0].votes[0][5]: quaternion 2 is not of unit "
       "norm"},
      {replaced("root: s", "root: t"), "bad.yaml:6:11: scenes[0].root: no ISM named 't'"},
      {replaced("expected_max_weight: 2", "expected_max_wieght: 2"),
       "bad.yaml:9:9: scenes[0].isms[0].expected_max_wieght: unknown key 'expected_max_wieght'; "
       "did you mean 'expected_max_weight'?"},
      {replaced("          - type: Cup\n            instance: \"0\"\n", "          - child: s\n"),
       "bad.yaml:12:20: scenes[0].isms[0].members[0].child: the root ISM cannot be a child"},
      {replaced("votes:\n              - [0, 1", "votes: []\n              - [0, 1"), "bad.yaml:"},
      {replaced("\"Cup\", \"Box\"", "\"Cup\", \"Cup\""),
       "bad.yaml:2:21: type_names[1]: duplicate name 'Cup'"},
  };
  // Every problem is reported, one per line: one of the lines is the expected one.
  for (const Case& c : cases) {
    const std::string error = errorOf(c.text);
    EXPECT_TRUE(error.rfind(c.expected, 0) == 0 ||
                error.find("\n" + c.expected) != std::string::npos)
        << "got: " << error << "\nexpected: " << c.expected;
  }
  EXPECT_EQ(errorOf("format: [").rfind("bad.yaml:", 0), 0u);
  EXPECT_THROW(readSceneModels(tempPath("does_not_exist.yaml")), ModelFileError);
}

// The model file is opened and parsed as every YAML input file (sim/io/yaml/yaml_document.h).
TEST(IsmModelFileTest, ADuplicateKeyIsAnErrorAtItsSecondOccurrence) {
  EXPECT_EQ(
      errorOf(replaced("        reference: 1\n", "        reference: 1\n        reference: 0\n")),
      "bad.yaml:11:9: scenes[0].isms[0].reference: duplicate key 'reference' (first given "
      "on line 10)");
  EXPECT_EQ(errorOf(std::string(kGood) + "type_names: [\"Cup\"]\n"),
            "bad.yaml:20:1: type_names: duplicate key 'type_names' (first given on line 2)");
}

TEST(IsmModelFileTest, ASyntaxErrorNamesFileLineAndKey) {
  const std::string error = errorOf(replaced("reference: 1", "reference: [1"));
  EXPECT_EQ(error.rfind("bad.yaml:", 0), 0u) << error;
  EXPECT_NE(error.find("YAML syntax error"), std::string::npos) << error;
  EXPECT_EQ(errorOf("format: \"asr-sim/scene-models/1"),
            "bad.yaml:1:32: format: YAML syntax error: illegal EOF in scalar (the file may be cut "
            "short)");
}

TEST(IsmModelFileTest, EveryProblemIsReportedNotOnlyTheFirst) {
  std::string text = replaced("type: Box", "type: Bx");
  text.replace(text.find("[0.5,"), 5, "[abc,");
  EXPECT_EQ(errorOf(text),
            "bad.yaml:15:18: scenes[0].isms[0].members[0].votes[0][0]: 'abc' is not a finite "
            "number\n"
            "bad.yaml:16:19: scenes[0].isms[0].members[1].type: type 'Bx' is not in type_names");
  EXPECT_EQ(errorOf(""),
            "bad.yaml:1:1: the file is empty (expected a mapping with the keys "
            "format, type_names, instance_ids, scenes)");
}

TEST(IsmModelFileTest, AMissingFileOrAFolderIsAnErrorNamingIt) {
  const std::string path = tempPath("does_not_exist.yaml");
  try {
    readSceneModels(path);
    FAIL() << "expected a ModelFileError";
  } catch (const ModelFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open the file");
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  try {
    readSceneModels(dir);
    FAIL() << "expected a ModelFileError";
  } catch (const ModelFileError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a model file");
  }
}

}  // namespace
}  // namespace asr::sim
