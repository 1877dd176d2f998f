#include "sim/assets/asset_manifest.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <string>

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

// "file:line:column" (1-based) where yaml-cpp knows the position, else just "file".
std::string where(const fs::path& file, const YAML::Mark& mark) {
  std::ostringstream s;
  s << file.string();
  if (!mark.is_null()) s << ':' << mark.line + 1 << ':' << mark.column + 1;
  return s.str();
}

[[noreturn]] void fail(const fs::path& file, const YAML::Mark& mark, const std::string& what) {
  throw MeshLoadError(where(file, mark) + ": malformed mesh manifest: " + what);
}

double readUnit(const fs::path& file, const std::string& mesh, const YAML::Node& value) {
  const std::string what = "key 'unit_m' of '" + mesh + "' must be a positive number";
  if (!value.IsScalar()) fail(file, value.Mark(), what);
  double unit = 0.0;
  try {
    unit = value.as<double>();
  } catch (const YAML::Exception&) {
    fail(file, value.Mark(), what + ", got '" + value.Scalar() + "'");
  }
  if (!std::isfinite(unit) || unit <= 0.0) {
    fail(file, value.Mark(), what + ", got '" + value.Scalar() + "'");
  }
  return unit;
}

UpAxis readUpAxis(const fs::path& file, const std::string& mesh, const YAML::Node& value) {
  const std::string text = value.IsScalar() ? value.Scalar() : std::string();
  if (text == "z" || text == "Z") return UpAxis::Z;
  if (text == "y" || text == "Y") return UpAxis::Y;
  fail(file, value.Mark(), "key 'up_axis' of '" + mesh + "' must be y or z, got '" + text + "'");
}

MeshUnits readEntry(const fs::path& file, const std::string& mesh, const YAML::Node& entry) {
  if (!entry.IsMap()) {
    fail(file, entry.Mark(), "entry '" + mesh + "' must be a map {unit_m: ..., up_axis: ...}");
  }
  std::optional<double> unit;
  std::optional<UpAxis> up;
  for (const auto& kv : entry) {
    const std::string key = kv.first.Scalar();
    if (key == "unit_m") {
      unit = readUnit(file, mesh, kv.second);
    } else if (key == "up_axis") {
      up = readUpAxis(file, mesh, kv.second);
    } else {
      fail(file, kv.first.Mark(),
           "unknown key '" + key + "' in entry '" + mesh + "' (expected unit_m, up_axis)");
    }
  }
  if (!unit) fail(file, entry.Mark(), "entry '" + mesh + "' lacks the key 'unit_m'");
  if (!up) fail(file, entry.Mark(), "entry '" + mesh + "' lacks the key 'up_axis'");
  return MeshUnits{*unit, *up};
}

}  // namespace

MeshManifest readMeshManifest(const fs::path& manifest_file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(manifest_file.string());
  } catch (const YAML::BadFile&) {
    throw MeshLoadError(manifest_file.string() + ": cannot read mesh manifest");
  } catch (const YAML::Exception& e) {
    fail(manifest_file, e.mark, "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) fail(manifest_file, root.Mark(), "expected a map with the key 'meshes'");
  YAML::Node meshes;
  for (const auto& kv : root) {
    if (kv.first.Scalar() != "meshes") {
      fail(manifest_file, kv.first.Mark(),
           "unknown key '" + kv.first.Scalar() + "' (expected meshes)");
    }
    meshes = kv.second;
  }
  if (!meshes.IsDefined()) fail(manifest_file, root.Mark(), "lacks the key 'meshes'");
  if (!meshes.IsMap() && !meshes.IsNull()) {
    fail(manifest_file, meshes.Mark(), "key 'meshes' must be a map of mesh paths");
  }

  MeshManifest manifest;
  manifest.file = manifest_file;
  const fs::path folder = fs::weakly_canonical(fs::absolute(manifest_file)).parent_path();
  if (meshes.IsNull()) return manifest;
  for (const auto& kv : meshes) {
    const std::string mesh = kv.first.Scalar();
    if (mesh.empty() || fs::path(mesh).is_absolute()) {
      fail(manifest_file, kv.first.Mark(),
           "mesh key '" + mesh + "' must be a path relative to the manifest's folder");
    }
    manifest.meshes[fs::weakly_canonical(folder / mesh)] =
        readEntry(manifest_file, mesh, kv.second);
  }
  return manifest;
}

std::optional<MeshUnits> findManifestUnits(const fs::path& mesh_file) {
  const fs::path mesh = fs::weakly_canonical(fs::absolute(mesh_file));
  for (fs::path dir = mesh.parent_path();; dir = dir.parent_path()) {
    const fs::path candidate = dir / "manifest.yaml";
    if (fs::is_regular_file(candidate)) {
      const MeshManifest manifest = readMeshManifest(candidate);
      if (const auto it = manifest.meshes.find(mesh); it != manifest.meshes.end()) {
        return it->second;
      }
    }
    if (dir == dir.root_path() || dir.empty()) return std::nullopt;
  }
}

}  // namespace asr::sim
