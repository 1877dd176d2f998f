#include <cmath>

#include "core/nbv/predicted_poses.h"
#include "sim/io/scenario/scenario_sections.h"

namespace asr::sim::scenario_io {
namespace {

constexpr double kUnitTolerance = 1e-3;

// Lines of sight (paper Sec. VI-B): unit vectors in the object frame.
std::vector<Eigen::Vector3d> readLinesOfSight(Context& ctx, const YamlField& field, bool& ok) {
  std::vector<Eigen::Vector3d> lines;
  const auto items = ctx.reader.list(field);
  if (!items) {
    ok = false;
    return lines;
  }
  if (items->size() > nbv::kMaxLinesOfSight) {
    ctx.reader.error(field, std::to_string(items->size()) + " lines of sight (at most " +
                                std::to_string(nbv::kMaxLinesOfSight) + ")");
    ok = false;
    return lines;
  }
  for (const auto& item : *items) {
    const auto v = ctx.reader.numbers(item, {3});
    if (!v) {
      ok = false;
      continue;
    }
    const double norm = v->norm();
    if (norm == 0.0) {
      ctx.reader.error(item, "a line of sight must not be the zero vector");
      ok = false;
    } else if (std::abs(norm - 1.0) > kUnitTolerance) {
      ctx.reader.error(
          item, "must be a unit vector (norm within 1e-3 of 1), got norm " + formatNumber(norm));
      ok = false;
    } else {
      lines.push_back(Eigen::Vector3d(*v).normalized());
    }
  }
  return lines;
}

// `box: {min: [x, y, z], max: [x, y, z]}`, m in the object frame, min < max on every axis.
std::optional<Eigen::AlignedBox3d> readBox(Context& ctx, const YamlField& field) {
  MapReader m(ctx.reader, field, {"min", "max"});
  if (!m.valid()) return std::nullopt;
  const auto min_field = m.require("min"), max_field = m.require("max");
  std::optional<Eigen::VectorXd> lo, hi;
  if (min_field) lo = ctx.reader.numbers(*min_field, {3});
  if (max_field) hi = ctx.reader.numbers(*max_field, {3});
  if (!lo || !hi) return std::nullopt;
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    if ((*lo)[i] < (*hi)[i]) continue;
    ctx.reader.error(*max_field, std::string("max ") + "xyz"[i] + " must be > min " + "xyz"[i] +
                                     " (" + formatNumber((*lo)[i]) + "), got " +
                                     formatNumber((*hi)[i]));
    ok = false;
  }
  if (!ok) return std::nullopt;
  return Eigen::AlignedBox3d(Eigen::Vector3d(*lo), Eigen::Vector3d(*hi));
}

std::optional<ObjectType> readObjectType(Context& ctx, const YamlField& field,
                                         std::vector<std::pair<std::string, int>>& names) {
  MapReader m(ctx.reader, field,
              {"name", "mesh", "size", "box", "color", "lines_of_sight", "detection_runtime"});
  if (!m.valid()) return std::nullopt;
  ObjectType t;
  bool ok = true;
  if (const auto name = m.requiredString("name")) {
    t.name = *name;
    checkUnique(ctx, *m.get("name"), *name, "object type name '" + *name + "'", names);
  } else {
    ok = false;
  }
  if (const auto mesh = m.get("mesh")) {
    const auto path = readExistingFile(ctx, *mesh, "mesh file");
    ok = ok && path.has_value();
    t.mesh_path = path.value_or("");
  }
  // Without a mesh the type is drawn and collided as its box: `size` standing on the origin, or
  // `box` with its corners in the object frame; one of them, never both.
  if (m.has("size") && m.has("box")) {
    ctx.reader.error(*m.get("box"), "give 'size' or 'box', not both");
    ok = false;
  } else if (const auto size = m.get("size")) {
    const auto s = ctx.reader.numbers(*size, {3}, NumberRange::positive());
    ok = ok && s.has_value();
    if (s) t.size = *s;
  } else if (const auto box = m.get("box")) {
    t.box = readBox(ctx, *box);
    ok = ok && t.box.has_value();
    if (t.box) t.size = t.box->sizes();
  } else if (!m.has("mesh")) {
    ctx.reader.sink().error(
        field.mark, childKeyPath(field.path, "size"),
        "missing required key 'size' or 'box' (one is required when there is no mesh)");
    ok = false;
  }
  if (const auto color = m.get("color")) {
    const auto c = readColor(ctx, *color);
    ok = ok && c.has_value();
    t.color = c.value_or(t.color);
  }
  if (const auto lines = m.get("lines_of_sight"))
    t.lines_of_sight = readLinesOfSight(ctx, *lines, ok);
  t.detection_runtime_s =
      m.number("detection_runtime", t.detection_runtime_s, NumberRange::positive());
  if (!ok) return std::nullopt;
  return t;
}

}  // namespace

std::vector<ObjectType> readObjectTypes(Context& ctx, const YamlField& field) {
  std::vector<ObjectType> types;
  const auto items = ctx.reader.list(field);
  if (!items) return types;
  std::vector<std::pair<std::string, int>> names;
  for (const auto& item : *items)
    if (auto t = readObjectType(ctx, item, names)) types.push_back(std::move(*t));
  // References are checked against every declared name, also of entries with other errors.
  std::vector<std::string> declared;
  for (const auto& [name, line] : names) declared.push_back(name);
  ctx.type_names = declared;
  return types;
}

}  // namespace asr::sim::scenario_io
