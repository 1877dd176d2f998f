#include "sim/assets/mesh_loader.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <array>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace asr::sim {
namespace {

const std::string kData = std::string(ASR_TEST_DATA_DIR) + "/meshes/";
const std::string kAssets = std::string(ASR_SOURCE_DIR) + "/assets/";

void expectCorners(const TriangleMesh& mesh, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                   float tol = 1e-5f) {
  EXPECT_TRUE((mesh.minCorner() - lo).norm() < tol)
      << "min corner " << mesh.minCorner().transpose() << ", expected " << lo.transpose();
  EXPECT_TRUE((mesh.maxCorner() - hi).norm() < tol)
      << "max corner " << mesh.maxCorner().transpose() << ", expected " << hi.transpose();
}

// The message of the MeshLoadError that loading `path` throws ("" if none).
std::string loadError(const std::string& path) {
  try {
    loadMesh(path);
  } catch (const MeshLoadError& e) {
    return e.what();
  }
  return "";
}

TEST(LoadMesh, ObjInMetresKeepsItsSizeAndStandsOnZeroHeight) {
  const TriangleMesh mesh = loadMesh(kAssets + "objects/box_big_red.obj");
  EXPECT_EQ(mesh.triangleCount(), 12u);
  EXPECT_EQ(mesh.positions.size(), 24u);  // joined per face: flat normals keep faces apart
  expectCorners(mesh, {-0.10f, -0.07f, 0.0f}, {0.10f, 0.07f, 0.10f});
  EXPECT_TRUE(mesh.colors.empty());
}

TEST(LoadMesh, ColladaYUpInCentimetresComesOutUprightInMetres) {
  // tea_box_cm.dae: 16 x 8 x 7 cm, height along the file's y, lifted by a node translation.
  const TriangleMesh mesh = loadMesh(kAssets + "objects/tea_box_cm.dae");
  EXPECT_EQ(mesh.triangleCount(), 12u);
  expectCorners(mesh, {-0.08f, -0.04f, 0.0f}, {0.08f, 0.04f, 0.07f});
}

TEST(LoadMesh, ColladaZUpInCentimetresIsUnchangedApartFromUnits) {
  // box_z_up_cm.dae: 10 x 20 x 30 cm, z up, moved by two nested nodes (z 10 + 5 cm, y 5 cm).
  const TriangleMesh mesh = loadMesh(kData + "box_z_up_cm.dae");
  expectCorners(mesh, {-0.05f, -0.05f, 0.0f}, {0.05f, 0.15f, 0.30f});
}

TEST(LoadMesh, ColladaIgnoresTheUnitsPassedIn) {
  const TriangleMesh mesh = loadMesh(kData + "box_z_up_cm.dae", MeshUnits{0.001, UpAxis::Y});
  expectCorners(mesh, {-0.05f, -0.05f, 0.0f}, {0.05f, 0.15f, 0.30f});
}

TEST(LoadMesh, ColladaNormalsFollowTheUpAxisConversion) {
  // The file's +y normals (its top face) must end up +z, on the top face at z = 0.07.
  const TriangleMesh mesh = loadMesh(kAssets + "objects/tea_box_cm.dae");
  int up = 0, down = 0;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (mesh.normals[i].isApprox(Eigen::Vector3f::UnitZ(), 1e-5f)) {
      ++up;
      EXPECT_NEAR(mesh.positions[i].z(), 0.07f, 1e-6f);
    }
    if (mesh.normals[i].isApprox(-Eigen::Vector3f::UnitZ(), 1e-5f)) {
      ++down;
      EXPECT_NEAR(mesh.positions[i].z(), 0.0f, 1e-6f);
    }
  }
  EXPECT_EQ(up, 4);
  EXPECT_EQ(down, 4);
}

TEST(LoadMesh, NodeTransformsThatMirrorOrShearKeepWindingAndNormalsRight) {
  // sheared_mirrored.dae: a unit box under scale(-1, 1, 1) and the shear x += y.
  const TriangleMesh mesh = loadMesh(kData + "sheared_mirrored.dae");
  expectCorners(mesh, {-1.0f, -0.5f, 0.0f}, {1.0f, 0.5f, 1.0f});
  ASSERT_EQ(mesh.triangleCount(), 12u);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f& a = mesh.positions[mesh.indices[t]];
    const Eigen::Vector3f& b = mesh.positions[mesh.indices[t + 1]];
    const Eigen::Vector3f& c = mesh.positions[mesh.indices[t + 2]];
    const Eigen::Vector3f winding = (b - a).cross(c - a).normalized();
    for (int k = 0; k < 3; ++k) {
      // Flat faces: each vertex normal is the face's outward normal, perpendicular to the face.
      EXPECT_TRUE(mesh.normals[mesh.indices[t + k]].isApprox(winding, 1e-5f))
          << "triangle " << t / 3 << ": normal " << mesh.normals[mesh.indices[t + k]].transpose()
          << ", winding " << winding.transpose();
    }
  }
}

TEST(LoadMesh, ExplicitUnitsScaleAndTurnAnObj) {
  const std::string mm = kData + "units/box_mm.obj";  // 100 x 60 x 40 mm
  expectCorners(loadMesh(mm, MeshUnits{0.001, UpAxis::Z}), {-0.05f, -0.03f, 0.0f},
                {0.05f, 0.03f, 0.04f});
  // The same numbers read as metres.
  expectCorners(loadMesh(mm, MeshUnits{}), {-50.0f, -30.0f, 0.0f}, {50.0f, 30.0f, 40.0f}, 1e-3f);
  // Height along the file's y, depth along its -z: y up turns it upright, (x, y, z) -> (x, -z, y).
  const std::string y_up = kData + "units/box_y_up.obj";
  expectCorners(loadMesh(y_up, MeshUnits{1.0, UpAxis::Y}), {-0.05f, 0.0f, 0.0f},
                {0.05f, 0.20f, 0.30f});
}

TEST(LoadMesh, ObjTakesItsUnitsFromTheManifestBesideIt) {
  expectCorners(loadMesh(kData + "units/box_mm.obj"), {-0.05f, -0.03f, 0.0f},
                {0.05f, 0.03f, 0.04f});
  expectCorners(loadMesh(kData + "units/box_y_up.obj"), {-0.05f, 0.0f, 0.0f},
                {0.05f, 0.20f, 0.30f});
}

TEST(LoadMesh, TheNearestManifestListingTheMeshWins) {
  // sub/box_cm.obj is listed only in ../manifest.yaml (cm): 10 x 20 x 30 cm.
  expectCorners(loadMesh(kData + "units/sub/box_cm.obj"), {-0.05f, -0.10f, 0.0f},
                {0.05f, 0.10f, 0.30f});
  // sub/box_inch.obj is listed in both; sub/manifest.yaml (inches) is nearer: 1 x 2 x 4 in.
  expectCorners(loadMesh(kData + "units/sub/box_inch.obj"), {-0.0127f, -0.0254f, 0.0f},
                {0.0127f, 0.0254f, 0.1016f});
}

TEST(LoadMesh, AnObjListedInNoManifestIsMetresZUp) {
  expectCorners(loadMesh(kData + "units/unlisted.obj"), {-0.25f, -0.25f, 0.0f},
                {0.25f, 0.25f, 0.5f});
}

TEST(LoadMesh, MissingFileIsAnErrorNamingIt) {
  const std::string msg = loadError(kData + "no_such_mesh.obj");
  EXPECT_NE(msg.find("no_such_mesh.obj"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
  EXPECT_THROW(loadMesh(kData + "no_such_mesh.obj", MeshUnits{}), MeshLoadError);
}

TEST(LoadMesh, CorruptFileIsAnErrorWithAssimpsReason) {
  const std::string msg = loadError(kData + "corrupt.dae");
  EXPECT_NE(msg.find("corrupt.dae"), std::string::npos) << msg;
  EXPECT_NE(msg.find("assimp: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed XML"), std::string::npos) << msg;
}

TEST(LoadMesh, FilesWithoutTrianglesAreErrors) {
  for (const char* name : {"empty.obj", "lines_only.obj"}) {
    const std::string msg = loadError(kData + name);
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
    EXPECT_NE(msg.find("no triangles"), std::string::npos) << msg;
  }
}

TEST(LoadMesh, NonFiniteVerticesAreAnError) {
  const std::string msg = loadError(kData + "nonfinite.obj");
  EXPECT_NE(msg.find("nonfinite.obj"), std::string::npos) << msg;
  EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
}

TEST(LoadMesh, BadUnitsAreAnError) {
  EXPECT_THROW(loadMesh(kData + "units/box_mm.obj", MeshUnits{0.0, UpAxis::Z}), MeshLoadError);
  EXPECT_THROW(loadMesh(kData + "units/box_mm.obj", MeshUnits{-1.0, UpAxis::Z}), MeshLoadError);
}

TEST(LoadMesh, NormalsAreUnitAndGeneratedWhenMissing) {
  for (const std::string& path : {kAssets + "objects/vase.obj", kData + "units/box_mm.obj",
                                  kData + "no_normals.obj", kData + "box_z_up_cm.dae"}) {
    const TriangleMesh mesh = loadMesh(path);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size()) << path;
    for (const auto& n : mesh.normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-5f) << path;
  }
  // Generated normals of the closed box point outward: away from its centre.
  const TriangleMesh box = loadMesh(kData + "no_normals.obj");
  const Eigen::Vector3f centre = 0.5f * (box.minCorner() + box.maxCorner());
  for (std::size_t i = 0; i < box.positions.size(); ++i) {
    EXPECT_GT(box.normals[i].dot(box.positions[i] - centre), 0.0f);
  }
}

TEST(LoadMesh, PerVertexColoursAreKept) {
  // colored.obj: red 1 on the +x side and 0 on the -x side, green 0.5, blue 0.25.
  const TriangleMesh mesh = loadMesh(kData + "colored.obj");
  ASSERT_EQ(mesh.colors.size(), mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const float red = mesh.positions[i].x() > 0 ? 1.0f : 0.0f;
    EXPECT_TRUE(mesh.colors[i].isApprox(Eigen::Vector4f(red, 0.5f, 0.25f, 1.0f), 1e-5f))
        << mesh.colors[i].transpose();
  }
}

TEST(MeshLibrary, ReturnsTheSameMeshForTheSameFile) {
  MeshLibrary library;
  const TriangleMesh& first = library.get(kAssets + "objects/cup.obj");
  const TriangleMesh& again = library.get(kAssets + "objects/cup.obj");
  const TriangleMesh& other_spelling = library.get(kAssets + "objects/../objects/./cup.obj");
  EXPECT_EQ(&first, &again);
  EXPECT_EQ(&first, &other_spelling);
  const TriangleMesh& plate = library.get(kAssets + "objects/plate.obj");
  EXPECT_NE(&first, &plate);
  EXPECT_EQ(&first, &library.get(kAssets + "objects/cup.obj"));  // still valid after an insert
}

TEST(MeshLibrary, UsesTheManifestAndReportsErrors) {
  MeshLibrary library;
  EXPECT_NEAR(library.get(kData + "units/box_mm.obj").extents().x(), 0.1f, 1e-6f);
  EXPECT_THROW(library.get(kData + "no_such_mesh.obj"), MeshLoadError);
}

// Four threads ask for the same meshes at once, in different orders and spellings, while the
// library is still loading them: each file is loaded once, every thread gets the same mesh, and
// the references stay valid while more meshes are added.
TEST(MeshLibrary, ServesSeveralThreadsAtOnce) {
  const std::array<std::string, 6> files{"objects/cup.obj",         "objects/plate.obj",
                                         "objects/tea_box_cm.dae",  "objects/../objects/cup.obj",
                                         "furniture/sideboard.obj", "objects/vase.obj"};
  MeshLibrary library;
  constexpr int kThreads = 4, kRounds = 200;
  std::vector<std::array<const TriangleMesh*, 6>> seen(kThreads);
  std::vector<int> changed(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < kRounds; ++round)
        for (std::size_t k = 0; k < files.size(); ++k) {
          const std::size_t i = (k + t) % files.size();
          const TriangleMesh* mesh = &library.get(kAssets + files[i]);
          if (round > 0 && mesh != seen[t][i]) ++changed[t];
          seen[t][i] = mesh;
        }
    });
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(changed[t], 0) << "thread " << t;
    EXPECT_EQ(seen[t], seen[0]) << "thread " << t;
    EXPECT_EQ(seen[t][0], seen[t][3]);  // two spellings of the cup
    for (const TriangleMesh* mesh : seen[t]) EXPECT_GT(mesh->triangleCount(), 0u);
  }
  EXPECT_EQ(seen[0][1], &library.get(kAssets + "objects/plate.obj"));
}

}  // namespace
}  // namespace asr::sim
