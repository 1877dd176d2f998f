#include "sim/assets/asset_manifest.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(ASR_TEST_DATA_DIR) / "meshes";

class ManifestFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("asr-assets-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
  }

  // The message of the MeshLoadError that reading `text` as a manifest throws ("" if none).
  std::string errorFor(const std::string& text) {
    try {
      readMeshManifest(write("manifest.yaml", text));
    } catch (const MeshLoadError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(ManifestFiles, ReadsUnitsByCanonicalPath) {
  const fs::path file = write("manifest.yaml",
                              "meshes:\n"
                              "  \"objects/cup.obj\": {unit_m: 0.01, up_axis: y}\n"
                              "  plate.obj:\n"
                              "    unit_m: 1\n"
                              "    up_axis: Z\n");
  const MeshManifest manifest = readMeshManifest(file);
  EXPECT_EQ(manifest.file, file);
  ASSERT_EQ(manifest.meshes.size(), 2u);
  const fs::path root = fs::canonical(dir_);
  const MeshUnits cup = manifest.meshes.at(root / "objects" / "cup.obj");
  EXPECT_DOUBLE_EQ(cup.metres_per_unit, 0.01);
  EXPECT_EQ(cup.up, UpAxis::Y);
  const MeshUnits plate = manifest.meshes.at(root / "plate.obj");
  EXPECT_DOUBLE_EQ(plate.metres_per_unit, 1.0);
  EXPECT_EQ(plate.up, UpAxis::Z);
}

TEST_F(ManifestFiles, AnEmptyMeshListIsValid) {
  EXPECT_TRUE(readMeshManifest(write("manifest.yaml", "meshes:\n")).meshes.empty());
  EXPECT_TRUE(readMeshManifest(write("manifest.yaml", "meshes: {}\n")).meshes.empty());
}

TEST_F(ManifestFiles, ErrorsNameTheFileLineAndKey) {
  const std::string file = (dir_ / "manifest.yaml").string();
  struct Case {
    std::string text, where, mentions;
  };
  // The manifest is opened and parsed as every YAML input file (sim/io/yaml/yaml_document.h):
  // "FILE:LINE:COLUMN: KEY.PATH: MESSAGE", duplicate keys and syntax errors included.
  const Case cases[] = {
      {"meshes:\n  a.obj: {unit_m: 1.0, up_axis: z}\n  b.obj: {unit_m: abc, up_axis: z}\n",
       ":3:19:", "meshes.b.obj.unit_m: expected a number, got 'abc'"},
      {"meshes:\n  a.obj: {unit_m: -2, up_axis: z}\n",
       ":2:19:", "meshes.a.obj.unit_m: must be > 0, got -2"},
      {"meshes:\n  a.obj: {unit_m: .inf, up_axis: z}\n", ":2:19:", "meshes.a.obj.unit_m:"},
      {"meshes:\n  a.obj: {unit_m: 1.0, up_axis: x}\n",
       ":2:33:", "meshes.a.obj.up_axis: expected y or z, got 'x'"},
      {"meshes:\n  a.obj: {unit_m: 1.0, up: z}\n",
       ":2:10:", ":2:24: meshes.a.obj.up: unknown key 'up'"},
      {"meshes:\n  a.obj: {unit_m: 1.0}\n",
       ":2:10:", "meshes.a.obj.up_axis: missing required key 'up_axis'"},
      {"meshes:\n  a.obj: 0.001\n", ":2:10:", "meshes.a.obj: expected a mapping"},
      {"meshes:\n  /abs/a.obj: {unit_m: 1.0, up_axis: z}\n", ":2:3:", "'/abs/a.obj'"},
      {"meshes: [a.obj]\n", ":1:9:", "meshes: expected a mapping of mesh paths"},
      {"mesh:\n  a.obj: {unit_m: 1.0, up_axis: z}\n", ":1:1:", "mesh: unknown key 'mesh'"},
      {"- a.obj\n", ":1:1:", "expected a mapping"},
      {"meshes:\n  a.obj: {unit_m: 1.0, up_axis: z\n", ":3:", "YAML syntax error"},
      {"meshes:\n  a.obj: {unit_m: 1.0, up_axis: z, unit_m: 2.0}\n",
       ":2:36:", "meshes.a.obj.unit_m: duplicate key 'unit_m' (first given on line 2)"},
      {"meshes:\n  a.obj: {unit_m: 1.0, up_axis: z}\n  a.obj: {unit_m: 2.0, up_axis: z}\n",
       ":3:3:", "meshes.a.obj: duplicate key 'a.obj' (first given on line 2)"},
      {"meshes:\n  a.obj: {unit_m: 1.0, up_axis: z}\nmeshes:\n",
       ":3:1:", "meshes: duplicate key 'meshes' (first given on line 1)"},
      {"", ":1:1:", "the file is empty (expected a mapping with the key 'meshes')"},
  };
  for (const Case& c : cases) {
    const std::string msg = errorFor(c.text);
    EXPECT_EQ(msg.rfind(file + c.where, 0), 0u) << "for:\n" << c.text << "got: " << msg;
    EXPECT_NE(msg.find(c.mentions), std::string::npos) << "for:\n" << c.text << "got: " << msg;
  }
}

TEST_F(ManifestFiles, EveryProblemIsReportedNotOnlyTheFirst) {
  const std::string msg =
      errorFor("meshes:\n  a.obj: {unit_m: abc, up_axis: z}\n  b.obj: {unit_m: 1.0, up_axis: w}\n");
  const std::string file = (dir_ / "manifest.yaml").string();
  EXPECT_EQ(msg, file + ":2:19: meshes.a.obj.unit_m: expected a number, got 'abc'\n" + file +
                     ":3:33: meshes.b.obj.up_axis: expected y or z, got 'w'");
}

TEST_F(ManifestFiles, AnUnreadableManifestIsAnError) {
  EXPECT_THROW(readMeshManifest(dir_ / "absent.yaml"), MeshLoadError);
  try {
    readMeshManifest(dir_);
    FAIL() << "expected a MeshLoadError";
  } catch (const MeshLoadError& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + ": is a directory, not a mesh manifest");
  }
}

TEST_F(ManifestFiles, LoadingAMeshReportsTheMalformedManifestCoveringIt) {
  fs::copy_file(kData / "units" / "box_mm.obj", dir_ / "box.obj");
  write("manifest.yaml", "meshes:\n  box.obj: {unit_m: 0.001, up_axis: w}\n");
  try {
    loadMesh((dir_ / "box.obj").string());
    FAIL() << "expected a MeshLoadError";
  } catch (const MeshLoadError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "manifest.yaml").string() + ":2:"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ManifestFiles, FindsTheNearestListingFolderUpwards) {
  fs::create_directories(dir_ / "deep" / "er");
  fs::copy_file(kData / "units" / "box_mm.obj", dir_ / "deep" / "er" / "box.obj");
  write("manifest.yaml", "meshes:\n  deep/er/box.obj: {unit_m: 0.001, up_axis: y}\n");
  write("deep/manifest.yaml", "meshes:\n  other.obj: {unit_m: 0.5, up_axis: z}\n");
  const auto units = findManifestUnits(dir_ / "deep" / "er" / "box.obj");
  ASSERT_TRUE(units.has_value());
  EXPECT_DOUBLE_EQ(units->metres_per_unit, 0.001);
  EXPECT_EQ(units->up, UpAxis::Y);
  // Through a relative spelling of the same file, too.
  const auto same = findManifestUnits(dir_ / "deep" / ".." / "deep" / "er" / "box.obj");
  ASSERT_TRUE(same.has_value());
  EXPECT_DOUBLE_EQ(same->metres_per_unit, 0.001);
  EXPECT_FALSE(findManifestUnits(dir_ / "deep" / "unlisted.obj").has_value());
}

TEST(MeshManifestData, TheTestManifestListsItsMeshes) {
  const MeshManifest manifest = readMeshManifest(kData / "units" / "manifest.yaml");
  EXPECT_EQ(manifest.meshes.size(), 4u);
  const fs::path mm = fs::canonical(kData / "units" / "box_mm.obj");
  EXPECT_DOUBLE_EQ(manifest.meshes.at(mm).metres_per_unit, 0.001);
}

}  // namespace
}  // namespace asr::sim
