#pragma once
// The meshes of one scenario uploaded to one renderer, each once: object types, mesh furniture,
// the robot's parts and a unit box for box-shaped parts.

#include <array>
#include <map>
#include <string>

#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/render/renderer.h"

namespace asr::sim {

// Folder of the project's own meshes (robot parts), compiled in as <source>/assets.
std::string projectAssetDir();

// The robot's parts, each a mesh of assets/robot/.
enum class RobotPart { Base, Ptu, StereoCamera };

class SceneMeshes {
 public:
  // Loads and uploads the robot's parts at once, which every picture draws, so that no picture
  // of a run pays for reading their files.
  SceneMeshes(Renderer& renderer, MeshLibrary& library);

  MeshId unitBox();                      // 1 x 1 x 1 m, centred on its origin
  MeshId mesh(const std::string& path);  // any mesh file, uploaded on first use
  // The bounding box of a mesh file's vertices in its own frame (loaded, not uploaded).
  Eigen::AlignedBox3d meshBounds(const std::string& path);
  MeshId robotPart(RobotPart part) const { return robot_parts_[static_cast<int>(part)]; }
  // The object type's mesh; a type without one is its box (ObjectType::boxO: `size` standing on
  // the origin, or `box` as given), returned as the unit box plus the scale and offset to draw
  // it with.
  struct Drawable {
    MeshId mesh = 0;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    Pose3 X_OM = Pose3::Identity();  // mesh frame in the object frame
    Eigen::AlignedBox3d bounds_O;    // what is drawn, in the object frame
  };
  Drawable objectType(const ObjectType& type);

 private:
  Renderer& renderer_;
  MeshLibrary& library_;
  std::map<std::string, MeshId> uploaded_;
  std::array<MeshId, 3> robot_parts_{};
};

}  // namespace asr::sim
