#include "sim/io/scenario/scenario_yaml_writer.h"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "core/geometry/angles.h"
#include "sim/io/scenario/scenario_sections.h"

namespace asr::sim {
namespace {

// A number with up to `decimals` decimals, trailing zeros dropped ("0.75", "-1", "0").
std::string num(double v, int decimals = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string deg(double rad) { return num(rad * 180.0 / kPi, 4); }

template <typename V>
std::string vec(const V& v, int decimals = 6) {
  std::string out = "[";
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    if (i) out += ", ";
    out += num(v[i], decimals);
  }
  out += "]";
  return out;
}

// A list of numbers (built by appending: GCC 12 warns falsely on "[" + std::string&&).
std::string list(std::initializer_list<double> values, int decimals = 6) {
  std::string out = "[";
  for (const double v : values) {
    if (out.size() > 1) out += ", ";
    out += num(v, decimals);
  }
  out += "]";
  return out;
}

std::string color(const Rgba& c) { return list({c.r, c.g, c.b}, 3); }

// Double quotes with backslash escapes: names and ids stay strings ("052052051100").
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  out += '"';
  return out;
}

std::string quaternion(const Eigen::Quaterniond& q) { return list({q.w(), q.x(), q.y(), q.z()}); }

std::string relative(const std::string& path, const std::filesystem::path& out_dir) {
  return std::filesystem::path(path).lexically_relative(out_dir).generic_string();
}

const char* kindName(FurnitureKind k) {
  switch (k) {
    case FurnitureKind::Box:
      return "box";
    case FurnitureKind::Table:
      return "table";
    case FurnitureKind::Shelf:
      return "shelf";
    case FurnitureKind::Rack:
      return "rack";
    case FurnitureKind::Mesh:
      return "mesh";
  }
  return "box";
}

void writeWorld(std::ostringstream& o, const World& w, const std::filesystem::path& out_dir) {
  o << "world:\n  room: {size: " << vec(w.room_size) << "}\n";
  o << "  boundary_walls: " << (w.boundary_walls ? "true" : "false") << "\n";
  o << "  wall_thickness: " << num(w.wall_thickness) << "\n";
  if (w.objects_may_overlap) o << "  objects_may_overlap: true\n";
  if (w.furniture.empty()) return;
  o << "  furniture:\n";
  for (const Furniture& f : w.furniture) {
    const Eigen::Vector3d p = f.X_WF.translation();
    const double yaw = std::atan2(f.X_WF.linear()(1, 0), f.X_WF.linear()(0, 0));
    o << "    - {name: " << quoted(f.name) << ", kind: " << kindName(f.kind)
      << ", position: " << vec(p) << ", yaw: " << deg(yaw);
    if (f.kind == FurnitureKind::Mesh) {
      o << ", mesh: " << quoted(relative(f.mesh_path, out_dir));
    } else {
      o << ", size: " << vec(f.size);
    }
    if (!f.shelf_levels.empty()) o << ",\n       levels: " << vec(f.shelf_levels);
    o << ", color: " << color(f.color) << "}\n";
  }
}

void writeTypes(std::ostringstream& o, const std::vector<ObjectType>& types,
                const std::filesystem::path& out_dir) {
  o << "object_types:\n";
  for (const ObjectType& t : types) {
    o << "  - name: " << quoted(t.name) << "\n";
    if (!t.mesh_path.empty()) o << "    mesh: " << quoted(relative(t.mesh_path, out_dir)) << "\n";
    if (t.box) {
      o << "    box: {min: " << vec(t.box->min()) << ", max: " << vec(t.box->max()) << "}\n";
    } else {
      o << "    size: " << vec(t.size) << "\n";
    }
    o << "    color: " << color(t.color) << "\n";
    if (!t.lines_of_sight.empty()) {
      o << "    lines_of_sight: [";
      for (std::size_t i = 0; i < t.lines_of_sight.size(); ++i)
        o << (i ? ", " : "") << vec(t.lines_of_sight[i]);
      o << "]\n";
    }
    o << "    detection_runtime: " << num(t.detection_runtime_s) << "\n";
  }
}

void writeRobot(std::ostringstream& o, const Robot& r) {
  o << "robot:\n";
  for (const scenario_io::RobotNumber& n : scenario_io::kRobotNumbers)
    o << "  " << n.key << ": " << (n.degrees ? deg(r.*n.member) : num(r.*n.member)) << "\n";
  o << "  ptu: {pan: [" << deg(r.ptu.pan_min) << ", " << deg(r.ptu.pan_max) << "], tilt: ["
    << deg(r.ptu.tilt_min) << ", " << deg(r.ptu.tilt_max)
    << "], pan_speed: " << deg(r.ptu.pan_speed) << ", tilt_speed: " << deg(r.ptu.tilt_speed)
    << "}\n";
  o << "  camera: {ptu_position: " << vec(r.mount.ptu_position_R)
    << ", pivot_offset: " << vec(r.mount.pivot_offset_T)
    << ",\n           stereo_baseline: " << num(r.mount.stereo_baseline)
    << ", fovx: " << deg(r.frustum.fovx) << ", fovy: " << deg(r.frustum.fovy)
    << ", ncp: " << num(r.frustum.ncp) << ", fcp: " << num(r.frustum.fcp) << "}\n";
}

void writeConstellations(std::ostringstream& o, const std::vector<Constellation>& cs) {
  o << "constellations:\n";
  for (const Constellation& c : cs) {
    const RobotStart& r = c.robot_start;
    o << "  - number: " << c.number << "\n";
    if (!c.description.empty()) o << "    description: " << quoted(c.description) << "\n";
    o << "    robot_start: {x: " << num(r.x) << ", y: " << num(r.y)
      << ", heading: " << deg(r.heading) << ", pan: " << deg(r.pan) << ", tilt: " << deg(r.tilt)
      << "}\n";
    o << "    present: [";
    for (std::size_t i = 0; i < c.present_scenes.size(); ++i)
      o << (i ? ", " : "") << quoted(c.present_scenes[i]);
    o << "]\n";
    o << "    objects:" << (c.objects.empty() ? " []" : "") << "\n";
    for (const PlacedObject& p : c.objects) {
      o << "      - {type: " << quoted(p.type) << ", id: " << quoted(p.id)
        << ", position: " << vec(p.X_WO.translation())
        << ",\n         orientation: " << quaternion(Eigen::Quaterniond(p.X_WO.linear())) << "}\n";
    }
  }
}

}  // namespace

std::string scenarioYaml(const Scenario& s, const std::string& header,
                         const std::filesystem::path& out_dir) {
  std::ostringstream o;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);)
    o << (line.empty() ? "#" : "# " + line) << "\n";
  o << "name: " << quoted(s.name) << "\n";
  writeWorld(o, s.world, out_dir);
  writeTypes(o, s.object_types, out_dir);
  writeRobot(o, s.robot);
  o << "scenes:\n";
  for (const SceneDemonstration& d : s.scenes) {
    if (d.recording_path.empty())
      throw std::invalid_argument("scenarioYaml: scene '" + d.name + "' has no recording");
    o << "  - name: " << quoted(d.name)
      << "\n    recording: {file: " << quoted(relative(d.recording_path, out_dir))
      << ", pattern: " << quoted(d.recording_pattern) << "}\n";
  }
  writeConstellations(o, s.constellations);
  o << "parameters:\n  seed: " << s.parameters.seed << "\n";
  return o.str();
}

}  // namespace asr::sim
