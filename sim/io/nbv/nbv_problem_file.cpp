#include "sim/io/nbv/nbv_problem_file.h"

#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "core/geometry/angles.h"
#include "core/geometry/occupancy_grid.h"
#include "sim/io/atomic_file.h"
#include "sim/io/yaml/parameter_yaml.h"
#include "sim/io/yaml/yaml_document.h"
#include "sim/io/yaml/yaml_fields.h"
#include "sim/io/yaml/yaml_reader.h"

namespace asr::sim {
namespace {

using nbv::NbvProblem;

constexpr int kFormatVersion = 1;

// The `current:` configuration, read and written.
const FieldTable<RobotConfiguration> kCurrent = {
    numberField("x", &RobotConfiguration::x), numberField("y", &RobotConfiguration::y),
    degreesField("heading", &RobotConfiguration::heading),
    degreesField("pan", &RobotConfiguration::pan), degreesField("tilt", &RobotConfiguration::tilt)};

void readCurrent(YamlReader& r, const YamlField& field, RobotConfiguration& c) {
  MapReader m(r, field, fieldKeys(kCurrent));
  readFields(m, kCurrent, c);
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
  if (static_cast<double>(width) * height > kMaxGridCells) {
    r.error(*m.get("width"), "the map would have " + std::to_string(1LL * width * height) +
                                 " cells (at most 2.5e+07, about 1 GB): make it smaller or its "
                                 "cells larger");
    return;
  }
  grid = OccupancyGrid(origin, *res, width, height, CellState::Unknown);
  const auto rows_field = m.require("rows");
  if (!rows_field) return;
  const auto rows = r.list(*rows_field);
  if (!rows) return;
  if (static_cast<int>(rows->size()) != height) {
    r.error(*rows_field,
            "expected " + std::to_string(height) + " rows, got " + std::to_string(rows->size()));
    return;
  }
  for (int iy = 0; iy < height; ++iy) {
    const auto text = r.string((*rows)[iy]);
    if (!text) continue;
    if (static_cast<int>(text->size()) != width) {
      r.error((*rows)[iy],
              "expected " + std::to_string(width) + " cells, got " + std::to_string(text->size()));
      continue;
    }
    for (int ix = 0; ix < width; ++ix) {
      const char ch = (*text)[ix];
      if (ch == '.')
        grid.setState(ix, iy, CellState::Free);
      else if (ch == '#')
        grid.setState(ix, iy, CellState::Occupied);
      else if (ch == '?')
        grid.setState(ix, iy, CellState::Unknown);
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
      if (const auto lines = r.list(*lf)) {
        if (lines->size() > nbv::kMaxLinesOfSight) {
          r.error(*lf, std::to_string(lines->size()) + " lines of sight (at most " +
                           std::to_string(nbv::kMaxLinesOfSight) + ")");
          continue;
        }
        for (const auto& l : *lines)
          if (const auto v = r.numbers(l, {3})) {
            if (v->norm() == 0)
              r.error(l, "a line of sight must not be the zero vector");
            else
              t.lines_O.emplace_back(*v);
          }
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
  // The largest cloud the NBV benchmarks measure (BM_NbvPoses/100000, 0.7 s an estimate); the
  // parsed YAML takes about 1 KB a pose.
  constexpr std::size_t kMaxPoses = 100000;
  if (items->size() > kMaxPoses) {
    r.error(field,
            std::to_string(items->size()) + " poses (at most " + std::to_string(kMaxPoses) + ")");
    return;
  }
  for (const auto& item : *items) {
    MapReader m(r, item, {"type", "id", "position", "orientation", "inactive"});
    if (!m.valid()) continue;
    const auto type = m.requiredString("type");
    const std::string id = m.string("id", "");
    std::optional<Eigen::VectorXd> pos, q;
    if (const auto f = m.require("position")) pos = r.numbers(*f, {3});
    if (const auto f = m.get("orientation"))
      q = r.numbers(*f, {4});
    else
      q = Eigen::Vector4d(1, 0, 0, 0);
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

// Found objects' boxes: [{position, orientation [w, x, y, z] (default identity), size}], m.
void readOccluders(YamlReader& r, const YamlField& field, std::vector<OrientedBox>& occluders) {
  const auto items = r.list(field);
  if (!items) return;
  // Each pose keeps a cone per occluder within reach: bounded so that 10^4 poses stay < 0.5 GB.
  constexpr std::size_t kMaxOccluders = 1000;
  if (items->size() > kMaxOccluders) {
    r.error(field, std::to_string(items->size()) + " occluders (at most " +
                       std::to_string(kMaxOccluders) + ")");
    return;
  }
  for (const auto& item : *items) {
    MapReader m(r, item, {"position", "orientation", "size"});
    if (!m.valid()) continue;
    std::optional<Eigen::VectorXd> pos, q, size;
    if (const auto f = m.require("position")) pos = r.numbers(*f, {3});
    if (const auto f = m.require("size")) size = r.numbers(*f, {3});
    if (const auto f = m.get("orientation"))
      q = r.numbers(*f, {4});
    else
      q = Eigen::Vector4d(1, 0, 0, 0);
    if (!pos || !q || !size) continue;
    if (q->norm() < 1e-9) {
      r.error(*m.get("orientation"), "orientation must not be the zero quaternion");
      continue;
    }
    if (!(size->minCoeff() > 0) || !(size->maxCoeff() <= 100)) {
      r.error(*m.get("size"), "every extent must be in (0, 100] m");
      continue;
    }
    const Eigen::Quaterniond quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
    occluders.push_back(
        OrientedBox{makePose(Eigen::Vector3d(*pos), quat.normalized()), Eigen::Vector3d(*size)});
  }
}

const InputKind kProblemFile{"an NBV problem file", "a mapping with 'nbv_problem: 1'"};

// The problem of a parsed document (nothing when the file could not be parsed, the reasons in
// the sink); throws the sink's ScenarioError if anything was reported.
NbvProblem readProblem(const std::optional<YAML::Node>& doc, DiagnosticSink& sink) {
  YamlReader r(sink);
  NbvProblem pb;
  if (doc) {
    const YamlField root{*doc, "", doc->Mark()};
    MapReader m(r, root,
                {"nbv_problem", "robot", "current", "nbv", "map", "types", "target_types", "poses",
                 "occluders"});
    if (m.valid()) {
      if (const auto f = m.require("nbv_problem"))
        (void)r.integer(*f, kFormatVersion, kFormatVersion, "format version 1");
      const auto robot = m.get("robot");
      const auto nbv = m.get("nbv");
      if (robot) readNbvHardware(r, *robot, pb.params);
      if (nbv) readNbvSettings(r, *nbv, NbvKeys::ProblemFile, pb.params);
      if (const auto f = m.get("current")) readCurrent(r, *f, pb.current);
      if (const auto f = m.require("map")) readMap(r, *f, pb.map);
      if (const auto f = m.require("types")) readTypes(r, *f, pb.poses);
      if (const auto f = m.get("target_types"))
        if (const auto list = r.list(*f))
          for (const auto& e : *list)
            if (const auto name = r.string(e)) {
              const int t = pb.poses.typeIndex(*name);
              if (t < 0)
                r.error(e, "unknown object type '" + *name + "'");
              else
                pb.target_types.push_back(t);
            }
      if (const auto f = m.require("poses")) readPoses(r, *f, pb.poses);
      if (const auto f = m.get("occluders")) readOccluders(r, *f, pb.occluders);
      // The keys of NbvParameters::validate() are those of the file, from its root.
      reportParameterErrors(r, root, pb.params.validate());
    }
  }
  sink.throwIfAny();
  return pb;
}

}  // namespace

NbvProblem parseNbvProblem(const std::string& text, const std::string& file_name) {
  DiagnosticSink sink(file_name);
  return readProblem(parseYamlDocument(text, kProblemFile, sink), sink);
}

NbvProblem loadNbvProblem(const std::string& path) {
  DiagnosticSink sink(path);
  return readProblem(loadYamlDocument(path, kProblemFile, sink), sink);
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
  out << YAML::Key << "robot" << YAML::Value;
  writeNbvHardware(out, p);
  out << YAML::Key << "nbv" << YAML::Value;
  writeNbvSettings(out, p);

  out << YAML::Key << "current" << YAML::Value << YAML::Flow << YAML::BeginMap;
  writeFields(out, kCurrent, pb.current);
  out << YAML::EndMap;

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
  out << YAML::EndSeq;
  if (!pb.occluders.empty()) {
    out << YAML::Key << "occluders" << YAML::Value << YAML::BeginSeq;
    for (const OrientedBox& b : pb.occluders) {
      const Eigen::Vector3d x = b.X_WB.translation();
      const Eigen::Quaterniond q(b.X_WB.linear());
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "position" << YAML::Value;
      flowVector(out, {x.x(), x.y(), x.z()});
      out << YAML::Key << "orientation" << YAML::Value;
      flowVector(out, {q.w(), q.x(), q.y(), q.z()});
      out << YAML::Key << "size" << YAML::Value;
      flowVector(out, {b.size.x(), b.size.y(), b.size.z()});
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveNbvProblem(const NbvProblem& problem, const std::string& path) {
  writeFileAtomically(path, nbvProblemYaml(problem));
}

}  // namespace asr::sim
