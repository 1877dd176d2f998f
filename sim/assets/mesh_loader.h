#pragma once
// Loading meshes through assimp, with units and up-axis handled so that every mesh comes out in
// metres with z up (docs/assets.md).
//  - COLLADA (.dae) carries <unit> and <up_axis> itself; assimp applies both.
//  - Formats without that information (OBJ, STL, PLY) take them from the nearest
//    `manifest.yaml` found in the mesh's folder or one of its parents (assets/manifest.yaml).

#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "sim/assets/mesh.h"

namespace asr::sim {

class MeshLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;  // message names the file and the reason
};

enum class UpAxis { Y, Z };

struct MeshUnits {
  double metres_per_unit = 1.0;  // e.g. 0.01 for a file in centimetres
  UpAxis up = UpAxis::Z;
};

// Loads one mesh file with the given units (ignored for formats that carry their own).
TriangleMesh loadMesh(const std::string& path, const MeshUnits& units);

// Loads one mesh file, taking its units from the manifest that covers it (or metres, z up, when
// no manifest lists it). Throws MeshLoadError for a missing, unreadable or empty file.
TriangleMesh loadMesh(const std::string& path);

// Caches loaded meshes by absolute path; shared by the world and the renderer, and by every run
// of a batch. Safe to call from several threads at once: a mutex guards the cache (a mesh not yet
// cached is loaded under it, so each file is loaded once). A returned reference stays valid as
// long as the library: meshes are never dropped nor moved.
class MeshLibrary {
 public:
  MeshLibrary() = default;
  MeshLibrary(const MeshLibrary&) = delete;
  MeshLibrary& operator=(const MeshLibrary&) = delete;

  const TriangleMesh& get(const std::string& path);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
};

}  // namespace asr::sim
