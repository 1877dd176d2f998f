#include "sim/io/ism/objects_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

// The objects file is opened and parsed as every YAML input file (sim/io/yaml/yaml_document.h).
class ObjectsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("asr-objects-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::create_directories(dir_);
    path_ = (dir_ / "objects.yaml").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string errorOf(const std::string& text) {
    std::ofstream(path_, std::ios::trunc) << text;
    try {
      loadObjectsFile(path_);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(ObjectsFile, ReadsTypesIdsAndPoses) {
  std::ofstream(path_) << "objects:\n  - {type: Cup, id: \"7\", position: [1, 2, 3], yaw: 90}\n";
  const auto objects = loadObjectsFile(path_);
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].type, "Cup");
  EXPECT_EQ(objects[0].id, "7");
  EXPECT_EQ(objects[0].line, 2);
  EXPECT_TRUE(objects[0].X_WO.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST_F(ObjectsFile, ADuplicateKeyIsAnErrorAtItsSecondOccurrence) {
  EXPECT_EQ(errorOf("objects:\n  - {type: Cup, position: [1, 2, 3], type: Box}\n"),
            path_ + ":2:38: objects[0].type: duplicate key 'type' (first given on line 2)");
}

TEST_F(ObjectsFile, ASyntaxErrorNamesFileLineAndKey) {
  const std::string error = errorOf("objects:\n  - {type: Cup, position: [1, 2, 3]\n");
  EXPECT_EQ(error.rfind(path_ + ":3:", 0), 0u) << error;
  EXPECT_NE(error.find("YAML syntax error"), std::string::npos) << error;
}

TEST_F(ObjectsFile, AnEmptyFileOrAFolderIsAnError) {
  EXPECT_EQ(errorOf(""), path_ + ":1:1: the file is empty (expected `objects: [...]`)");
  EXPECT_EQ(errorOf("# nothing\n"), path_ + ":1:1: the file is empty (expected `objects: [...]`)");
  try {
    loadObjectsFile(dir_.string());
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + ": is a directory, not an objects file");
  }
}

}  // namespace
}  // namespace asr::sim
