#include "sim/io/nbv_problem_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "core/geometry/angles.h"
#include "sim/io/atomic_file.h"
#include "sim/io/yaml_document.h"
#include "sim/io/yaml_reader.h"

namespace asr::sim {
namespace {

using nbv::NbvParameters;
using nbv::NbvProblem;

constexpr int kFormatVersion = 1;

Eigen::Vector3d vec3(MapReader& m, const std::string& key, const Eigen::Vector3d& fallback) {
  const auto f = m.get(key);
  if (!f) return fallback;
  const auto v = m.reader().numbers(*f, {3});
  return v ? Eigen::Vector3d(*v) : fallback;
}

template <typename E>
E enumValue(MapReader& m, const std::string& key, E fallback, E (*parse)(const std::string&)) {
  const auto f = m.get(key);
  if (!f) return fallback;
  const auto s = m.reader().string(*f);
  if (!s) return fallback;
  try {
    return parse(*s);
  } catch (const std::invalid_argument& e) {
    m.reader().error(*f, e.what());
    return fallback;
  }
}

void readRobot(YamlReader& r, const YamlField& field, NbvParameters& p) {
  MapReader m(r, field, {"radius", "frustum", "ptu", "mount"});
  p.robot_radius = m.number("radius", p.robot_radius, NumberRange::nonNegative());
  if (const auto f = m.get("frustum")) {
    MapReader fr(r, *f, {"fovx", "fovy", "ncp", "fcp"});
    p.frustum.fovx = fr.degrees("fovx", p.frustum.fovx, NumberRange::open(0, 180));
    p.frustum.fovy = fr.degrees("fovy", p.frustum.fovy, NumberRange::open(0, 180));
    p.frustum.ncp = fr.number("ncp", p.frustum.ncp, NumberRange::positive());
    p.frustum.fcp = fr.number("fcp", p.frustum.fcp, NumberRange::positive());
    if (p.frustum.fcp <= p.frustum.ncp) r.error(*f, "fcp must be greater than ncp");
  }
  if (const auto f = m.get("ptu")) {
    MapReader t(r, *f, {"pan_min", "pan_max", "tilt_min", "tilt_max", "pan_speed", "tilt_speed"});
    p.ptu.pan_min = t.degrees("pan_min", p.ptu.pan_min, NumberRange::closed(-180, 180));
    p.ptu.pan_max = t.degrees("pan_max", p.ptu.pan_max, NumberRange::closed(-180, 180));
    p.ptu.tilt_min = t.degrees("tilt_min", p.ptu.tilt_min, NumberRange::closed(-90, 90));
    p.ptu.tilt_max = t.degrees("tilt_max", p.ptu.tilt_max, NumberRange::closed(-90, 90));
    p.ptu.pan_speed = t.degrees("pan_speed", p.ptu.pan_speed, NumberRange::positive());
    p.ptu.tilt_speed = t.degrees("tilt_speed", p.ptu.tilt_speed, NumberRange::positive());
    if (p.ptu.pan_min > p.ptu.pan_max) r.error(*f, "pan_min must be <= pan_max");
    if (p.ptu.tilt_min > p.ptu.tilt_max) r.error(*f, "tilt_min must be <= tilt_max");
  }
  if (const auto f = m.get("mount")) {
    MapReader t(r, *f, {"ptu_position", "pivot_offset", "stereo_baseline"});
    p.mount.ptu_position_R = vec3(t, "ptu_position", p.mount.ptu_position_R);
    p.mount.pivot_offset_T = vec3(t, "pivot_offset", p.mount.pivot_offset_T);
    p.stereo_baseline = t.number("stereo_baseline", p.stereo_baseline, NumberRange::nonNegative());
    p.mount.stereo_baseline = p.stereo_baseline;
  }
}

void readNbv(YamlReader& r, const YamlField& field, NbvParameters& p) {
  MapReader m(r, field,
              {"sphere_samples", "spacing_rule", "start_spacing", "min_spacing", "box_radii", "hex_radius",
               "spacing_exponent", "stop_rule", "epsilon",
               "position_threshold", "max_iterations", "normal_angle_threshold",
               "update_angle_threshold", "line_reference", "use_side_utility",
               "use_proximity_utility", "use_orientation_utility", "omega_utility", "omega_pan",
               "omega_tilt", "omega_rotation", "omega_base", "omega_recognition", "sigma_base",
               "aggregation", "object_set_search", "stereo_mode"});
  p.sphere_samples = m.integer("sphere_samples", p.sphere_samples, 1, "a positive integer");
  p.spacing_rule = enumValue(m, "spacing_rule", p.spacing_rule, &nbv::parseSpacingRule);
  p.start_spacing = m.number("start_spacing", p.start_spacing, NumberRange::positive());
  p.min_spacing = m.number("min_spacing", p.min_spacing, NumberRange::positive());
  p.box_radii = m.number("box_radii", p.box_radii, NumberRange::nonNegative());
  p.hex_radius = m.number("hex_radius", p.hex_radius, NumberRange::positive());
  p.spacing_exponent = m.number("spacing_exponent", p.spacing_exponent, NumberRange::closed(0, 2));
  p.stop_rule = enumValue(m, "stop_rule", p.stop_rule, &nbv::parseStopRule);
  p.epsilon = m.number("epsilon", p.epsilon, NumberRange::nonNegative());
  p.position_threshold =
      m.number("position_threshold", p.position_threshold, NumberRange::nonNegative());
  p.max_iterations = m.integer("max_iterations", p.max_iterations, 1, "a positive integer");
  p.normal_angle_threshold = m.degrees("normal_angle_threshold", p.normal_angle_threshold,
                                       NumberRange::leftOpen(0, 180));
  p.update_angle_threshold = m.degrees("update_angle_threshold", p.update_angle_threshold,
                                       NumberRange::leftOpen(0, 180));
  p.line_reference = enumValue(m, "line_reference", p.line_reference, &nbv::parseLineReference);
  p.use_side_utility = m.boolean("use_side_utility", p.use_side_utility);
  p.use_proximity_utility = m.boolean("use_proximity_utility", p.use_proximity_utility);
  p.use_orientation_utility = m.boolean("use_orientation_utility", p.use_orientation_utility);
  p.omega_utility = m.number("omega_utility", p.omega_utility, NumberRange::positive());
  p.omega_pan = m.number("omega_pan", p.omega_pan, NumberRange::nonNegative());
  p.omega_tilt = m.number("omega_tilt", p.omega_tilt, NumberRange::nonNegative());
  p.omega_rotation = m.number("omega_rotation", p.omega_rotation, NumberRange::nonNegative());
  p.omega_base = m.number("omega_base", p.omega_base, NumberRange::nonNegative());
  p.omega_recognition =
      m.number("omega_recognition", p.omega_recognition, NumberRange::nonNegative());
  p.sigma_base = m.number("sigma_base", p.sigma_base, NumberRange::positive());
  p.aggregation = enumValue(m, "aggregation", p.aggregation, &nbv::parseAggregation);
  p.object_set_search =
      enumValue(m, "object_set_search", p.object_set_search, &nbv::parseObjectSetSearch);
  p.stereo_mode = enumValue(m, "stereo_mode", p.stereo_mode, &parseStereoMode);
}

void readCurrent(YamlReader& r, const YamlField& field, RobotConfiguration& c) {
  MapReader m(r, field, {"x", "y", "heading", "pan", "tilt"});
  c.x = m.number("x", c.x);
  c.y = m.number("y", c.y);
  c.heading = m.degrees("heading", c.heading);
  c.pan = m.degrees("pan", c.pan);
  c.tilt = m.degrees("tilt", c.tilt);
}

void readMap(YamlReader& r, const YamlField& field, OccupancyGrid& grid) {
  MapReader m(r, field, {"origin", "resolution", "width", "height", "rows"});
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  if (const auto f = m.require("origin"))
    if (const auto v = r.numbers(*f, {2})) origin = *v;
  const auto res = m.requiredNumber("resolution", NumberRange::positive());
  const int width = m.integer("width", 0, 0, "a non-negative integer");
  const int height = m.integer("height", 0, 0, "a non-negative integer");
  if (!res) return;
  grid = OccupancyGrid(origin, *res, width, height, CellState::Unknown);
  const auto rows_field = m.require("rows");
  if (!rows_field) return;
  const auto rows = r.list(*rows_field);
  if (!rows) return;
  if (static_cast<int>(rows->size()) != height) {
    r.error(*rows_field, "expected " + std::to_string(height) + " rows, got " +
                             std::to_string(rows->size()));
    return;
  }
  for (int iy = 0; iy < height; ++iy) {
    const auto text = r.string((*rows)[iy]);
    if (!text) continue;
    if (static_cast<int>(text->size()) != width) {
      r.error((*rows)[iy], "expected " + std::to_string(width) + " cells, got " +
                               std::to_string(text->size()));
      continue;
    }
    for (int ix = 0; ix < width; ++ix) {
      const char ch = (*text)[ix];
      if (ch == '.') grid.setState(ix, iy, CellState::Free);
      else if (ch == '#') grid.setState(ix, iy, CellState::Occupied);
      else if (ch == '?') grid.setState(ix, iy, CellState::Unknown);
      else {
        r.error((*rows)[iy], std::string("unknown cell '") + ch + "' (use '.', '#' or '?')");
        break;
      }
    }
  }
}

void readTypes(YamlReader& r, const YamlField& field, nbv::PredictedPoses& poses) {
  const auto items = r.list(field);
  if (!items) return;
  for (const auto& item : *items) {
    MapReader m(r, item, {"name", "detection_runtime", "lines_of_sight"});
    if (!m.valid()) continue;
    nbv::PoseType t;
    const auto name = m.requiredString("name");
    t.detection_runtime_s = m.number("detection_runtime", 3.0, NumberRange::positive());
    if (const auto lf = m.get("lines_of_sight"))
      if (const auto lines = r.list(*lf))
        for (const auto& l : *lines)
          if (const auto v = r.numbers(l, {3})) {
            if (v->norm() == 0) r.error(l, "a line of sight must not be the zero vector");
            else t.lines_O.emplace_back(*v);
          }
    if (!name) continue;
    t.name = *name;
    try {
      poses.addType(t);
    } catch (const std::invalid_argument& e) {
      r.error(item, e.what());
    }
  }
}

void readPoses(YamlReader& r, const YamlField& field, nbv::PredictedPoses& poses) {
  const auto items = r.list(field);
  if (!items) return;
  for (const auto& item : *items) {
    MapReader m(r, item, {"type", "id", "position", "orientation", "inactive"});
    if (!m.valid()) continue;
    const auto type = m.requiredString("type");
    const std::string id = m.string("id", "");
    std::optional<Eigen::VectorXd> pos, q;
    if (const auto f = m.require("position")) pos = r.numbers(*f, {3});
    if (const auto f = m.get("orientation")) q = r.numbers(*f, {4});
    else q = Eigen::Vector4d(1, 0, 0, 0);
    if (!type || !pos || !q) continue;
    const int t = poses.typeIndex(*type);
    if (t < 0) {
      r.error(*m.get("type"), "unknown object type '" + *type + "'");
      continue;
    }
    if (q->norm() < 1e-9) {
      r.error(*m.get("orientation"), "orientation must not be the zero quaternion");
      continue;
    }
    const Eigen::Quaterniond quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
    const std::size_t i = poses.addPose(t, id, makePose(Eigen::Vector3d(*pos), quat.normalized()));
    if (const auto f = m.get("inactive"))
      if (const auto list = r.list(*f))
        for (const auto& e : *list) {
          const auto k = r.integer(e, 0, 1000000, "a line index");
          if (!k) continue;
          if (*k >= static_cast<long long>(poses.poses()[i].active.size()))
            r.error(e, "line index " + std::to_string(*k) + " out of range");
          else
            poses.setActive(i, static_cast<std::size_t>(*k), false);
        }
  }
}

}  // namespace

NbvProblem parseNbvProblem(const std::string& text, const std::string& file_name) {
  DiagnosticSink sink(file_name);
  YamlReader r(sink);
  NbvProblem pb;
  const auto doc = parseYamlDocument(text, sink);
  if (doc) {
    const YamlField root{*doc, "", doc->Mark()};
    MapReader m(r, root,
                {"nbv_problem", "robot", "current", "nbv", "map", "types", "target_types", "poses"});
    if (m.valid()) {
      if (const auto f = m.require("nbv_problem"))
        (void)r.integer(*f, kFormatVersion, kFormatVersion, "format version 1");
      if (const auto f = m.get("robot")) readRobot(r, *f, pb.params);
      if (const auto f = m.get("nbv")) readNbv(r, *f, pb.params);
      if (const auto f = m.get("current")) readCurrent(r, *f, pb.current);
      if (const auto f = m.require("map")) readMap(r, *f, pb.map);
      if (const auto f = m.require("types")) readTypes(r, *f, pb.poses);
      if (const auto f = m.get("target_types"))
        if (const auto list = r.list(*f))
          for (const auto& e : *list)
            if (const auto name = r.string(e)) {
              const int t = pb.poses.typeIndex(*name);
              if (t < 0) r.error(e, "unknown object type '" + *name + "'");
              else pb.target_types.push_back(t);
            }
      if (const auto f = m.require("poses")) readPoses(r, *f, pb.poses);
      if (sink.empty()) {
        try {
          nbv::validate(pb.params);
        } catch (const std::invalid_argument& e) {
          sink.error(doc->Mark(), "", e.what());
        }
      }
    }
  }
  sink.throwIfAny();
  return pb;
}

NbvProblem loadNbvProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read NBV problem file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseNbvProblem(ss.str(), path);
}

namespace {

YAML::Emitter& flowVector(YAML::Emitter& out, std::initializer_list<double> v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double x : v) out << x;
  return out << YAML::EndSeq;
}

}  // namespace

std::string nbvProblemYaml(const NbvProblem& pb) {
  const auto& p = pb.params;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "nbv_problem" << YAML::Value << kFormatVersion;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "radius" << YAML::Value << p.robot_radius;
  out << YAML::Key << "frustum" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "fovx" << YAML::Value << radToDeg(p.frustum.fovx) << YAML::Key << "fovy" << YAML::Value
      << radToDeg(p.frustum.fovy) << YAML::Key << "ncp" << YAML::Value << p.frustum.ncp
      << YAML::Key << "fcp" << YAML::Value << p.frustum.fcp << YAML::EndMap;
  out << YAML::Key << "ptu" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [k, v] : {std::pair{"pan_min", p.ptu.pan_min}, {"pan_max", p.ptu.pan_max},
                             {"tilt_min", p.ptu.tilt_min}, {"tilt_max", p.ptu.tilt_max},
                             {"pan_speed", p.ptu.pan_speed}, {"tilt_speed", p.ptu.tilt_speed}})
    out << YAML::Key << k << YAML::Value << radToDeg(v);
  out << YAML::EndMap;
  out << YAML::Key << "mount" << YAML::Value << YAML::BeginMap;
  const auto& a = p.mount.ptu_position_R;
  const auto& b = p.mount.pivot_offset_T;
  out << YAML::Key << "ptu_position" << YAML::Value;
  flowVector(out, {a.x(), a.y(), a.z()});
  out << YAML::Key << "pivot_offset" << YAML::Value;
  flowVector(out, {b.x(), b.y(), b.z()});
  out << YAML::Key << "stereo_baseline" << YAML::Value << p.stereo_baseline << YAML::EndMap;
  out << YAML::EndMap;

  out << YAML::Key << "nbv" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sphere_samples" << YAML::Value << p.sphere_samples;
  out << YAML::Key << "spacing_rule" << YAML::Value << nbv::toString(p.spacing_rule);
  out << YAML::Key << "start_spacing" << YAML::Value << p.start_spacing;
  out << YAML::Key << "min_spacing" << YAML::Value << p.min_spacing;
  out << YAML::Key << "box_radii" << YAML::Value << p.box_radii;
  out << YAML::Key << "hex_radius" << YAML::Value << p.hex_radius;
  out << YAML::Key << "spacing_exponent" << YAML::Value << p.spacing_exponent;
  out << YAML::Key << "stop_rule" << YAML::Value << nbv::toString(p.stop_rule);
  out << YAML::Key << "epsilon" << YAML::Value << p.epsilon;
  out << YAML::Key << "position_threshold" << YAML::Value << p.position_threshold;
  out << YAML::Key << "max_iterations" << YAML::Value << p.max_iterations;
  out << YAML::Key << "normal_angle_threshold" << YAML::Value << radToDeg(p.normal_angle_threshold);
  out << YAML::Key << "update_angle_threshold" << YAML::Value << radToDeg(p.update_angle_threshold);
  out << YAML::Key << "line_reference" << YAML::Value << nbv::toString(p.line_reference);
  out << YAML::Key << "use_side_utility" << YAML::Value << p.use_side_utility;
  out << YAML::Key << "use_proximity_utility" << YAML::Value << p.use_proximity_utility;
  out << YAML::Key << "use_orientation_utility" << YAML::Value << p.use_orientation_utility;
  for (const auto& [k, v] :
       {std::pair{"omega_utility", p.omega_utility}, {"omega_pan", p.omega_pan},
        {"omega_tilt", p.omega_tilt}, {"omega_rotation", p.omega_rotation},
        {"omega_base", p.omega_base}, {"omega_recognition", p.omega_recognition},
        {"sigma_base", p.sigma_base}})
    out << YAML::Key << k << YAML::Value << v;
  out << YAML::Key << "aggregation" << YAML::Value << nbv::toString(p.aggregation);
  out << YAML::Key << "object_set_search" << YAML::Value << nbv::toString(p.object_set_search);
  out << YAML::Key << "stereo_mode" << YAML::Value << toString(p.stereo_mode);
  out << YAML::EndMap;

  const auto& c = pb.current;
  out << YAML::Key << "current" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x"
      << YAML::Value << c.x << YAML::Key << "y" << YAML::Value << c.y << YAML::Key << "heading"
      << YAML::Value << radToDeg(c.heading) << YAML::Key << "pan" << YAML::Value
      << radToDeg(c.pan) << YAML::Key << "tilt" << YAML::Value << radToDeg(c.tilt) << YAML::EndMap;

  const auto& g = pb.map;
  out << YAML::Key << "map" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "origin" << YAML::Value;
  flowVector(out, {g.origin().x(), g.origin().y()});
  out << YAML::Key << "resolution" << YAML::Value << g.resolution();
  out << YAML::Key << "width" << YAML::Value << g.width();
  out << YAML::Key << "height" << YAML::Value << g.height();
  out << YAML::Key << "rows" << YAML::Value << YAML::BeginSeq;
  for (int iy = 0; iy < g.height(); ++iy) {
    std::string row(static_cast<std::size_t>(g.width()), '?');
    for (int ix = 0; ix < g.width(); ++ix) {
      const CellState s = g.state(ix, iy);
      row[ix] = s == CellState::Free ? '.' : (s == CellState::Occupied ? '#' : '?');
    }
    out << YAML::DoubleQuoted << row;
  }
  out << YAML::EndSeq << YAML::EndMap;

  out << YAML::Key << "types" << YAML::Value << YAML::BeginSeq;
  for (const auto& t : pb.poses.types()) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << t.name << YAML::Key
        << "detection_runtime" << YAML::Value << t.detection_runtime_s << YAML::Key
        << "lines_of_sight" << YAML::Value << YAML::BeginSeq;
    for (const auto& l : t.lines_O) flowVector(out, {l.x(), l.y(), l.z()});
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!pb.target_types.empty()) {
    out << YAML::Key << "target_types" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int t : pb.target_types) out << pb.poses.types()[t].name;
    out << YAML::EndSeq;
  }
  out << YAML::Key << "poses" << YAML::Value << YAML::BeginSeq;
  for (const auto& pose : pb.poses.poses()) {
    const Eigen::Vector3d x = pose.X_WB.translation();
    const Eigen::Quaterniond q(pose.X_WB.linear());
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value
        << pb.poses.types()[pose.type].name << YAML::Key << "id" << YAML::Value
        << YAML::DoubleQuoted << pose.instance_id << YAML::Key << "position" << YAML::Value;
    flowVector(out, {x.x(), x.y(), x.z()});
    out << YAML::Key << "orientation" << YAML::Value;
    flowVector(out, {q.w(), q.x(), q.y(), q.z()});
    bool any_inactive = false;
    for (auto a_flag : pose.active) any_inactive |= !a_flag;
    if (any_inactive) {
      out << YAML::Key << "inactive" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (std::size_t k = 0; k < pose.active.size(); ++k)
        if (!pose.active[k]) out << static_cast<int>(k);
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveNbvProblem(const NbvProblem& problem, const std::string& path) {
  writeFileAtomically(path, nbvProblemYaml(problem));
}

}  // namespace asr::sim
