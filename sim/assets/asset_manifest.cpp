#include "sim/assets/asset_manifest.h"

#include <string>

#include "sim/io/yaml/yaml_document.h"
#include "sim/io/yaml/yaml_reader.h"

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

const InputKind kManifest{"a mesh manifest", "a mapping with the key 'meshes'"};

std::optional<UpAxis> readUpAxis(YamlReader& r, const YamlField& field) {
  const auto text = r.string(field);
  if (!text) return std::nullopt;
  if (*text == "z" || *text == "Z") return UpAxis::Z;
  if (*text == "y" || *text == "Y") return UpAxis::Y;
  r.error(field, "expected y or z, got '" + *text + "'");
  return std::nullopt;
}

// One entry {unit_m, up_axis}; nothing when it is bad (reported).
std::optional<MeshUnits> readEntry(YamlReader& r, const YamlField& field) {
  MapReader m(r, field, {"unit_m", "up_axis"});
  if (!m.valid()) return std::nullopt;
  const auto unit = m.requiredNumber("unit_m", NumberRange::positive());
  std::optional<UpAxis> up;
  if (const auto f = m.require("up_axis")) up = readUpAxis(r, *f);
  if (!unit || !up) return std::nullopt;
  return MeshUnits{*unit, *up};
}

void readMeshes(YamlReader& r, const YamlField& field, const fs::path& folder,
                MeshManifest& manifest) {
  if (field.node.IsNull()) return;  // `meshes:` with nothing listed
  if (!field.node.IsMap()) {
    r.error(field, "expected a mapping of mesh paths, got " + describeNode(field.node));
    return;
  }
  for (const auto& kv : field.node) {
    const YAML::Node& key = kv.first;
    const YAML::Node& value = kv.second;
    if (!key.IsScalar()) {
      r.sink().error(key.Mark(), field.path, "keys must be mesh paths, got " + describeNode(key));
      continue;
    }
    const std::string mesh = key.Scalar();
    const std::string path = childKeyPath(field.path, mesh);
    if (mesh.empty() || fs::path(mesh).is_absolute()) {
      r.sink().error(key.Mark(), path,
                     "mesh key '" + mesh + "' must be a path relative to the manifest's folder");
      continue;
    }
    const auto units =
        readEntry(r, YamlField{value, path, value.IsNull() ? key.Mark() : value.Mark()});
    if (units) manifest.meshes[fs::weakly_canonical(folder / mesh)] = *units;
  }
}

}  // namespace

MeshManifest readMeshManifest(const fs::path& manifest_file) {
  DiagnosticSink sink(manifest_file.string());
  MeshManifest manifest;
  manifest.file = manifest_file;
  if (const auto document = loadYamlDocument(manifest_file.string(), kManifest, sink)) {
    YamlReader r(sink);
    MapReader top(r, YamlField{*document, "", document->Mark()}, {"meshes"});
    const fs::path folder = fs::weakly_canonical(fs::absolute(manifest_file)).parent_path();
    if (const auto meshes = top.require("meshes")) readMeshes(r, *meshes, folder, manifest);
  }
  if (!sink.empty()) throw MeshLoadError(diagnosticLines(sink.sorted()));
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
