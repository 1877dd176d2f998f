#pragma once
// The mesh manifest (assets/manifest.yaml, docs/assets.md): units and up axis of meshes in formats
// that carry neither (OBJ, STL, PLY), keyed by their path relative to the manifest's folder:
//
//   meshes:
//     "objects/cup.obj": {unit_m: 1.0, up_axis: z}
//
// Both keys are required; unit_m is metres per file unit (> 0), up_axis is y or z.

#include <filesystem>
#include <map>
#include <optional>

#include "sim/assets/mesh_loader.h"

namespace asr::sim {

struct MeshManifest {
  std::filesystem::path file;                         // the manifest.yaml that was read
  std::map<std::filesystem::path, MeshUnits> meshes;  // by absolute, canonical mesh path
};

// Reads and checks one manifest, opened and parsed as every YAML input file is
// (sim/io/yaml/yaml_document.h: duplicate keys and syntax errors are errors). Throws MeshLoadError
// listing every problem, one per line as "FILE:LINE:COLUMN: KEY.PATH: MESSAGE", if it cannot be
// read or is malformed.
MeshManifest readMeshManifest(const std::filesystem::path& manifest_file);

// The units of `mesh_file` from the nearest `manifest.yaml` that lists it, looking in the mesh's
// folder first and then in each parent folder up to the root; nullopt if none lists it.
std::optional<MeshUnits> findManifestUnits(const std::filesystem::path& mesh_file);

}  // namespace asr::sim
