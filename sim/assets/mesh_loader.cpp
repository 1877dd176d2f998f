#include "sim/assets/mesh_loader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "sim/assets/asset_manifest.h"

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw MeshLoadError("cannot load mesh '" + path + "': " + reason);
}

bool isCollada(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".dae";
}

// Y up -> Z up, (x, y, z) -> (x, -z, y): a proper rotation (+90 deg about x).
Eigen::Matrix3d yUpToZUp() {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return R;
}

// From the file's coordinates (after assimp's own COLLADA normalisation) to metres, z up.
Eigen::Affine3d fileToObject(const std::string& path, const MeshUnits& units) {
  Eigen::Affine3d T = Eigen::Affine3d::Identity();
  if (isCollada(path)) {
    // assimp bakes <unit> and <up_axis> into the root node, always producing Y-up metres.
    T.linear() = yUpToZUp();
    return T;
  }
  T.linear() =
      (units.up == UpAxis::Y ? yUpToZUp() : Eigen::Matrix3d::Identity()) * units.metres_per_unit;
  return T;
}

Eigen::Affine3d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d M;
  for (unsigned row = 0; row < 4; ++row) {
    for (unsigned col = 0; col < 4; ++col) M(row, col) = m[row][col];
  }
  return Eigen::Affine3d(M);
}

bool usable(const Eigen::Vector3f& n) { return n.allFinite() && n.norm() > 0.5f; }

class SceneFlattener {
 public:
  explicit SceneFlattener(const aiScene& scene) : scene_(scene) {}

  // Appends every triangle mesh instanced below `node`, in the frame X_ON = X_OP * node.
  void visit(const aiNode& node, const Eigen::Affine3d& X_OP) {
    const Eigen::Affine3d X_ON = X_OP * toEigen(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i) append(*scene_.mMeshes[node.mMeshes[i]], X_ON);
    for (unsigned i = 0; i < node.mNumChildren; ++i) visit(*node.mChildren[i], X_ON);
  }

  TriangleMesh take() {
    if (!any_colour_) out_.colors.clear();
    return std::move(out_);
  }

 private:
  void append(const aiMesh& in, const Eigen::Affine3d& X_OM) {
    // SortByPType splits points and lines off into meshes of their own; only triangles count.
    // (Triangulated polygons also carry aiPrimitiveType_NGONEncodingFlag.)
    if ((in.mPrimitiveTypes & ~aiPrimitiveType_NGONEncodingFlag) != aiPrimitiveType_TRIANGLE) {
      return;
    }
    const Eigen::Matrix3d normal_map = X_OM.linear().inverse().transpose();
    // A mirroring transform would turn outward (counter-clockwise) triangles inside out.
    const bool mirrored = X_OM.linear().determinant() < 0;
    const auto first = static_cast<std::uint32_t>(out_.positions.size());
    for (unsigned v = 0; v < in.mNumVertices; ++v) {
      const aiVector3D& p = in.mVertices[v];
      out_.positions.push_back((X_OM * Eigen::Vector3d(p.x, p.y, p.z)).cast<float>());
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      if (in.mNormals) {
        const aiVector3D& m = in.mNormals[v];
        n = (normal_map * Eigen::Vector3d(m.x, m.y, m.z)).normalized().cast<float>();
      }
      out_.normals.push_back(n);
      if (in.mColors[0]) {
        const aiColor4D& c = in.mColors[0][v];
        out_.colors.emplace_back(c.r, c.g, c.b, c.a);
        any_colour_ = true;
      } else {
        out_.colors.emplace_back(1.0f, 1.0f, 1.0f, 1.0f);  // only kept if another part has colours
      }
    }
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      const unsigned b = mirrored ? 2 : 1, c = mirrored ? 1 : 2;
      out_.indices.insert(out_.indices.end(), {first + face.mIndices[0], first + face.mIndices[b],
                                               first + face.mIndices[c]});
    }
  }

  const aiScene& scene_;
  TriangleMesh out_;
  bool any_colour_ = false;
};

// Normals that assimp could not give (degenerate neighbourhoods, zero normals in the file) are
// replaced by the area-weighted normal of the triangles around the vertex.
void repairNormals(TriangleMesh& mesh) {
  if (std::all_of(mesh.normals.begin(), mesh.normals.end(), usable)) return;
  std::vector<Eigen::Vector3f> sum(mesh.positions.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const Eigen::Vector3f area =
        (mesh.positions[b] - mesh.positions[a]).cross(mesh.positions[c] - mesh.positions[a]);
    for (const std::uint32_t i : {a, b, c}) sum[i] += area;
  }
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    if (usable(mesh.normals[i])) continue;
    mesh.normals[i] = sum[i].norm() > 0 ? sum[i].normalized() : Eigen::Vector3f::UnitZ();
  }
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, const MeshUnits& units) {
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(path, "file not found");
  if (!fs::is_regular_file(path, ec)) fail(path, "not a regular file");
  if (!(units.metres_per_unit > 0.0) || !std::isfinite(units.metres_per_unit)) {
    fail(path, "metres_per_unit must be a positive number");
  }

  Assimp::Importer importer;
  // Degenerate triangles become lines or points (split off, then skipped) instead of being
  // removed by an absolute area threshold that would eat small triangles of metre-scale files.
  importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, false);
  importer.SetPropertyBool(AI_CONFIG_PP_FD_CHECKAREA, false);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                         aiProcess_FindDegenerates;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene) fail(path, std::string("assimp: ") + importer.GetErrorString());
  // Validation rejects a scene without meshes; that case deserves the plainer message below.
  if (scene->mNumMeshes == 0 || !scene->mRootNode) fail(path, "the file has no triangles");
  scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure);
  if (!scene) fail(path, std::string("assimp: ") + importer.GetErrorString());

  SceneFlattener flattener(*scene);
  flattener.visit(*scene->mRootNode, fileToObject(path, units));
  TriangleMesh mesh = flattener.take();
  if (mesh.triangleCount() == 0) fail(path, "the file has no triangles");
  for (const auto& p : mesh.positions) {
    if (!p.allFinite()) fail(path, "the file has non-finite vertex coordinates");
  }
  repairNormals(mesh);
  return mesh;
}

TriangleMesh loadMesh(const std::string& path) {
  // COLLADA carries its own units; for other formats a missing file is reported by loadMesh.
  if (isCollada(path) || !fs::is_regular_file(path)) return loadMesh(path, MeshUnits{});
  return loadMesh(path, findManifestUnits(path).value_or(MeshUnits{}));
}

const TriangleMesh& MeshLibrary::get(const std::string& path) {
  std::error_code ec;
  fs::path key = fs::weakly_canonical(fs::absolute(path), ec);
  if (ec) key = fs::absolute(path).lexically_normal();
  const std::lock_guard<std::mutex> lock(mutex_);
  if (const auto it = meshes_.find(key.string()); it != meshes_.end()) return *it->second;
  auto mesh = std::make_shared<const TriangleMesh>(loadMesh(key.string()));
  return *meshes_.emplace(key.string(), std::move(mesh)).first->second;
}

}  // namespace asr::sim
