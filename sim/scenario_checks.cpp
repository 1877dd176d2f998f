#include "sim/scenario_checks.h"

#include <cstdio>
#include <set>

#include "core/robot/kinematics.h"
#include "sim/io/scenario/scenario_loader.h"
#include "sim/physics/collision_world.h"

namespace asr::sim {
namespace {

// The diagnostic at `key_path`, or at its closest parent the source map knows.
Diagnostic at(const Scenario& s, std::string key_path, const std::string& message) {
  const std::string full = key_path;
  while (!key_path.empty() && !s.source_map.count(key_path)) {
    const auto cut = key_path.find_last_of(".[");
    key_path = cut == std::string::npos ? "" : key_path.substr(0, cut);
  }
  SourceLocation loc;
  if (auto it = s.source_map.find(key_path); it != s.source_map.end()) loc = it->second;
  return Diagnostic{s.source_path, loc.line, loc.column, full, message};
}

std::string formatMetres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f m", v);
  return buf;
}

void checkMeshes(const Scenario& s, MeshLibrary& meshes, std::vector<Diagnostic>& out) {
  for (std::size_t i = 0; i < s.world.furniture.size(); ++i) {
    const auto& f = s.world.furniture[i];
    if (f.kind != FurnitureKind::Mesh) continue;
    try {
      meshes.get(f.mesh_path);
    } catch (const MeshLoadError& e) {
      out.push_back(at(s, "world.furniture[" + std::to_string(i) + "].mesh", e.what()));
    }
  }
  for (std::size_t i = 0; i < s.object_types.size(); ++i) {
    const auto& t = s.object_types[i];
    if (t.mesh_path.empty()) continue;
    try {
      meshes.get(t.mesh_path);
    } catch (const MeshLoadError& e) {
      out.push_back(at(s, "object_types[" + std::to_string(i) + "].mesh", e.what()));
    }
  }
}

void checkConstellation(const Scenario& s, std::size_t index, MeshLibrary& meshes,
                        std::vector<Diagnostic>& out) {
  const Constellation& c = s.constellations[index];
  const std::string key = "constellations[" + std::to_string(index) + "]";
  const CollisionWorld world(s, c, meshes);

  // The base must stand free; its height is that of the pan-tilt unit.
  const double body_height = s.robot.mount.ptu_position_R.z();
  if (world.cylinderCollides(c.robot_start.x, c.robot_start.y, s.robot.radius, body_height))
    out.push_back(at(s, key + ".robot_start",
                     "the robot's footprint (radius " + formatMetres(s.robot.radius) +
                         ") at the start pose overlaps furniture, a wall or an object"));

  std::set<std::string> reported;
  for (const auto& p : world.objectPenetrations(0.01, !s.world.objects_may_overlap)) {
    for (std::size_t j = 0; j < c.objects.size(); ++j) {
      const std::string name = c.objects[j].type + "/" + c.objects[j].id;
      if ((p.a != name && p.b != name) || !reported.insert(name).second) continue;
      const std::string other = p.a == name ? p.b : p.a;
      out.push_back(
          at(s, key + ".objects[" + std::to_string(j) + "]",
             "object " + name + " is " + formatMetres(p.depth) + " deep inside " + other));
    }
  }
}

}  // namespace

std::vector<Diagnostic> checkScenarioGeometry(const Scenario& s, MeshLibrary& meshes) {
  std::vector<Diagnostic> out;
  checkMeshes(s, meshes, out);
  if (!out.empty()) return out;  // the worlds below need every mesh
  for (std::size_t i = 0; i < s.constellations.size(); ++i) checkConstellation(s, i, meshes, out);
  return out;
}

Scenario loadCheckedScenario(const std::string& path, MeshLibrary& meshes) {
  Scenario s = loadScenario(path);
  auto problems = checkScenarioGeometry(s, meshes);
  if (!problems.empty()) throw ScenarioError(std::move(problems));
  return s;
}

}  // namespace asr::sim
