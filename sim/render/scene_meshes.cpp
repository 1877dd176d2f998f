#include "sim/render/scene_meshes.h"

namespace asr::sim {

std::string projectAssetDir() { return ASR_ASSET_DIR; }

SceneMeshes::SceneMeshes(Renderer& renderer, MeshLibrary& library)
    : renderer_(renderer), library_(library) {
  const std::string dir = projectAssetDir() + "/robot/";
  robot_parts_ = {mesh(dir + "mild_base.obj"), mesh(dir + "ptu.obj"),
                  mesh(dir + "stereo_camera.obj")};
}

MeshId SceneMeshes::unitBox() {
  const std::string key = "<unit box>";
  if (auto it = uploaded_.find(key); it != uploaded_.end()) return it->second;
  return uploaded_[key] = renderer_.upload(makeBoxMesh(Eigen::Vector3f::Ones()));
}

MeshId SceneMeshes::mesh(const std::string& path) {
  if (auto it = uploaded_.find(path); it != uploaded_.end()) return it->second;
  return uploaded_[path] = renderer_.upload(library_.get(path));
}

Eigen::AlignedBox3d SceneMeshes::meshBounds(const std::string& path) {
  const TriangleMesh& loaded = library_.get(path);
  return {loaded.minCorner().cast<double>(), loaded.maxCorner().cast<double>()};
}

SceneMeshes::Drawable SceneMeshes::objectType(const ObjectType& type) {
  if (!type.mesh_path.empty()) {
    Drawable d;
    d.mesh = mesh(type.mesh_path);
    d.bounds_O = meshBounds(type.mesh_path);
    return d;
  }
  // The unit box (centred on its origin) scaled to the type's box and moved to its centre.
  Drawable d;
  d.mesh = unitBox();
  d.bounds_O = type.boxO();
  d.scale = d.bounds_O.sizes();
  d.X_OM = Eigen::Translation3d(d.bounds_O.center());
  return d;
}

}  // namespace asr::sim
