#include "sim/io/scenario/variant_scenario.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "core/geometry/angles.h"
#include "core/scenario/detection_profile.h"
#include "sim/io/scenario/scenario_sections.h"
#include "sim/io/yaml/diagnostic.h"
#include "sim/io/yaml/yaml_diagnostics.h"
#include "sim/io/yaml/yaml_document.h"

namespace asr::sim {
namespace {

std::string exact(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string list(std::initializer_list<double> values) {
  std::string out = "[";
  for (double v : values) out += (out.size() > 1 ? ", " : "") + exact(v);
  return out + "]";
}

// A YAML double-quoted scalar of `text`.
std::string quoted(const std::string& text) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << text;
  return e.c_str();
}

// `path` (absolute) relative to `dir` when both lie on one tree, else absolute.
std::string relativeTo(const std::string& path, const std::filesystem::path& dir) {
  std::error_code ec;
  const auto abs_dir = std::filesystem::absolute(dir, ec).lexically_normal();
  if (ec) return path;
  const auto rel = std::filesystem::path(path).lexically_relative(abs_dir);
  return rel.empty() ? path : rel.string();
}

void rewritePath(YAML::Node node, const char* key, const std::filesystem::path& base_dir,
                 const std::filesystem::path& out_dir) {
  if (!node.IsMap() || !node[key] || !node[key].IsScalar()) return;
  std::filesystem::path p(node[key].Scalar());
  if (p.is_relative()) p = base_dir / p;
  node[key] = relativeTo(p.lexically_normal().string(), out_dir);
}

void rewriteListPaths(YAML::Node list, const char* key, const std::filesystem::path& base_dir,
                      const std::filesystem::path& out_dir) {
  if (!list || !list.IsSequence()) return;
  for (YAML::Node item : list) rewritePath(item, key, base_dir, out_dir);
}

const InputKind kConstellation{"a constellation", "a mapping of constellation keys"};

}  // namespace

std::string constellationYaml(const Constellation& c) {
  std::ostringstream y;
  const RobotStart& r = c.robot_start;
  y << "number: " << c.number << "\n";
  y << "description: " << quoted(c.description) << "\n";
  y << "robot_start: {x: " << exact(r.x) << ", y: " << exact(r.y)
    << ", heading: " << exact(radToDeg(r.heading)) << ", pan: " << exact(radToDeg(r.pan))
    << ", tilt: " << exact(radToDeg(r.tilt)) << "}\n";
  y << "present: [";
  for (std::size_t i = 0; i < c.present_scenes.size(); ++i)
    y << (i ? ", " : "") << quoted(c.present_scenes[i]);
  y << "]\n";
  y << "objects:\n";
  for (const PlacedObject& o : c.objects) {
    const Eigen::Vector3d p = o.X_WO.translation();
    const Eigen::Quaterniond q(o.X_WO.rotation());
    y << "  - {type: " << quoted(o.type) << ", id: " << quoted(o.id)
      << ", position: " << list({p.x(), p.y(), p.z()})
      << ", orientation: " << list({q.w(), q.x(), q.y(), q.z()}) << "}\n";
  }
  return y.str();
}

Constellation readConstellationYaml(const Scenario& s, const std::string& yaml_text) {
  DiagnosticSink sink(s.source_path);
  const auto document = parseYamlDocument(yaml_text, kConstellation, sink);
  if (!document) sink.throwIfAny();
  YAML::Node as_list(YAML::NodeType::Sequence);
  as_list.push_back(*document);
  YamlReader reader(sink);
  std::vector<std::string> types;
  for (const ObjectType& t : s.object_types) types.push_back(t.name);
  std::vector<std::string> scenes;
  for (const SceneDemonstration& d : s.scenes) scenes.push_back(d.name);
  scenario_io::Context ctx{
      reader, std::filesystem::path(s.source_path).parent_path(), s.world.room_size, types, true,
      scenes};
  auto constellations = scenario_io::readConstellations(
      ctx, YamlField{as_list, "constellations", document->Mark()}, s.robot);
  sink.throwIfAny();
  if (constellations.size() != 1)
    throw std::logic_error("readConstellationYaml: expected one constellation");
  return constellations.front();
}

std::string variantScenarioYaml(const Scenario& s, const std::string& constellation_yaml,
                                const std::string& name, std::uint64_t seed,
                                const std::filesystem::path& out_dir,
                                const std::optional<DetectionProfile>& detection) {
  // The file is read again as the loader read it; one changed since (or a constellation text
  // that is no YAML mapping) is reported as the loader would, naming the file.
  DiagnosticSink sink(s.source_path);
  auto root =
      loadYamlDocument(s.source_path, {"a scenario file", "a mapping of scenario keys"}, sink);
  if (root && !root->IsMap()) sink.error(root->Mark(), "", "expected a mapping of scenario keys");
  DiagnosticSink constellation_sink(s.source_path);
  const auto constellation =
      parseYamlDocument(constellation_yaml, kConstellation, constellation_sink);
  sink.throwIfAny();
  constellation_sink.throwIfAny();
  const std::filesystem::path base_dir = std::filesystem::path(s.source_path).parent_path();
  (*root)["name"] = name;
  YAML::Node constellations(YAML::NodeType::Sequence);
  constellations.push_back(*constellation);
  YAML::Node& r = *root;
  r["constellations"] = constellations;
  r["parameters"]["seed"] = seed;
  if (detection) {
    YAML::Node profile(YAML::NodeType::Map);
    profile["profile"] = toString(*detection);
    r["simulation"]["detection"] = profile;
  }
  rewriteListPaths(r["object_types"], "mesh", base_dir, out_dir);
  if (r["world"]) rewriteListPaths(r["world"]["furniture"], "mesh", base_dir, out_dir);
  if (r["scenes"] && r["scenes"].IsSequence())
    for (YAML::Node scene : r["scenes"]) rewritePath(scene["recording"], "file", base_dir, out_dir);
  YAML::Emitter out;
  out << r;
  return "# A variant written by `asr evaluate --write-scenarios` (docs/evaluation.md); replay it\n"
         "# with `asr run` on this file.\n" +
         std::string(out.c_str()) + "\n";
}

}  // namespace asr::sim
