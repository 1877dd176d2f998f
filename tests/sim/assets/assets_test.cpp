// The shipped meshes in assets/: every one loads, has the documented size and frame, and is
// wound counter-clockwise from outside (docs/assets.md).
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <filesystem>
#include <set>
#include <string>

#include "sim/assets/asset_manifest.h"
#include "sim/assets/mesh_loader.h"

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = fs::path(ASR_SOURCE_DIR) / "assets";

// Triangles whose winding disagrees with their vertex normals (inside out), area > 0 only.
int insideOutTriangles(const TriangleMesh& mesh) {
  int bad = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const Eigen::Vector3f area =
        (mesh.positions[b] - mesh.positions[a]).cross(mesh.positions[c] - mesh.positions[a]);
    if (area.norm() < 1e-12f) continue;
    bad += area.dot(mesh.normals[a] + mesh.normals[b] + mesh.normals[c]) <= 0.0f;
  }
  return bad;
}

TEST(Assets, EveryManifestMeshLoadsWithASaneSizeAndOutwardWinding) {
  const MeshManifest manifest = readMeshManifest(kAssets / "manifest.yaml");
  EXPECT_GE(manifest.meshes.size(), 17u);
  for (const auto& [path, units] : manifest.meshes) {
    SCOPED_TRACE(path.string());
    ASSERT_TRUE(fs::is_regular_file(path));
    const TriangleMesh mesh = loadMesh(path.string());
    EXPECT_GT(mesh.triangleCount(), 0u);
    EXPECT_GE(mesh.extents().maxCoeff(), 0.01f);
    EXPECT_LE(mesh.extents().maxCoeff(), 3.0f);
    EXPECT_GT(mesh.extents().minCoeff(), 0.0f);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (const auto& n : mesh.normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-5f);
    EXPECT_EQ(insideOutTriangles(mesh), 0);
  }
}

TEST(Assets, EveryMeshWithoutItsOwnUnitsIsInTheManifest) {
  const MeshManifest manifest = readMeshManifest(kAssets / "manifest.yaml");
  int dae = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kAssets)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".dae") {
      ++dae;
      EXPECT_EQ(manifest.meshes.count(fs::canonical(entry.path())), 0u)
          << entry.path() << ": COLLADA carries its own units";
      EXPECT_EQ(insideOutTriangles(loadMesh(entry.path().string())), 0) << entry.path();
    } else if (ext == ".obj" || ext == ".stl" || ext == ".ply") {
      EXPECT_EQ(manifest.meshes.count(fs::canonical(entry.path())), 1u)
          << entry.path() << " is not listed in assets/manifest.yaml";
    }
  }
  EXPECT_GE(dae, 1);
}

struct Expected {
  const char* path;  // below assets/
  Eigen::Vector3f lo, hi;
  float tol = 1e-5f;
};

TEST(Assets, MeshesHaveTheirDocumentedBoundsInTheirObjectFrame) {
  const Expected table[] = {
      // Objects: origin at the centre of the bottom face.
      {"objects/box_big_red.obj", {-0.10f, -0.07f, 0}, {0.10f, 0.07f, 0.10f}},
      {"objects/box_purple.obj", {-0.08f, -0.05f, 0}, {0.08f, 0.05f, 0.12f}},
      {"objects/box_small_red.obj", {-0.05f, -0.04f, 0}, {0.05f, 0.04f, 0.06f}},
      {"objects/box_yellow.obj", {-0.06f, -0.06f, 0}, {0.06f, 0.06f, 0.08f}},
      {"objects/cup.obj", {-0.04f, -0.04f, 0}, {0.06f, 0.04f, 0.10f}},  // handle on +x
      {"objects/plate.obj", {-0.12f, -0.12f, 0}, {0.12f, 0.12f, 0.02f}},
      {"objects/tea_box.obj", {-0.08f, -0.04f, 0}, {0.08f, 0.04f, 0.07f}},
      {"objects/tea_box_cm.dae", {-0.08f, -0.04f, 0}, {0.08f, 0.04f, 0.07f}},
      {"objects/cereal_box.obj", {-0.095f, -0.035f, 0}, {0.095f, 0.035f, 0.28f}},
      {"objects/milk_carton.obj", {-0.035f, -0.035f, 0}, {0.035f, 0.035f, 0.20f}},
      {"objects/salt_shaker.obj", {-0.025f, -0.025f, 0}, {0.025f, 0.025f, 0.09f}},
      {"objects/pepper_mill.obj", {-0.025f, -0.025f, 0}, {0.025f, 0.025f, 0.16f}},
      {"objects/vase.obj", {-0.07f, -0.07f, 0}, {0.07f, 0.07f, 0.25f}, 2e-3f},  // spline belly
      // Furniture: origin at the centre of the footprint on the floor.
      {"furniture/sideboard.obj", {-0.60f, -0.225f, 0}, {0.60f, 0.225f, 0.85f}},
      {"furniture/chair.obj", {-0.225f, -0.225f, 0}, {0.225f, 0.225f, 0.90f}},
      // Robot parts: each in the frame of the link it belongs to.
      {"robot/mild_base.obj", {-0.35f, -0.35f, 0}, {0.35f, 0.35f, 1.40f}},
      {"robot/ptu.obj", {-0.05f, -0.04f, -0.075f}, {0.05f, 0.04f, 0.025f}},
      {"robot/stereo_camera.obj", {-0.03f, -0.10f, -0.02f}, {0.05f, 0.10f, 0.02f}},
  };
  for (const Expected& e : table) {
    const TriangleMesh mesh = loadMesh((kAssets / e.path).string());
    EXPECT_LT((mesh.minCorner() - e.lo).cwiseAbs().maxCoeff(), e.tol)
        << e.path << ": min " << mesh.minCorner().transpose();
    EXPECT_LT((mesh.maxCorner() - e.hi).cwiseAbs().maxCoeff(), e.tol)
        << e.path << ": max " << mesh.maxCorner().transpose();
  }
}

TEST(Assets, TheRobotBaseMarksItsFrontOnPlusX) {
  // The arrowhead on the top plate (z = 0.35 .. 0.37) reaches x = 0.32 and points along +x.
  const TriangleMesh base = loadMesh((kAssets / "robot/mild_base.obj").string());
  float front = -1, back = 1;
  for (const auto& p : base.positions) {
    if (p.z() > 0.36f && p.z() < 0.38f && std::abs(p.y()) < 0.09f) {
      front = std::max(front, p.x());
      back = std::min(back, p.x());
    }
  }
  EXPECT_NEAR(front, 0.32f, 1e-5f);
  EXPECT_NEAR(back, 0.18f, 1e-5f);
}

TEST(Assets, StereoLensesSitAtHalfTheBaselineAndLookAlongPlusX) {
  const TriangleMesh camera = loadMesh((kAssets / "robot/stereo_camera.obj").string());
  std::set<int> lens_y_tenth_mm;
  for (std::size_t i = 0; i < camera.positions.size(); ++i) {
    const Eigen::Vector3f& p = camera.positions[i];
    if (p.x() > 0.049f && camera.normals[i].isApprox(Eigen::Vector3f::UnitX(), 1e-5f) &&
        std::abs(p.z()) < 1e-6f && std::abs(std::abs(p.y()) - 0.0765f) < 1e-4f) {
      lens_y_tenth_mm.insert(static_cast<int>(std::lround(p.y() * 10000)));
    }
  }
  EXPECT_EQ(lens_y_tenth_mm, (std::set<int>{-765, 765}));
}

}  // namespace
}  // namespace asr::sim
