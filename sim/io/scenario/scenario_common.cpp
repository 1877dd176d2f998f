#include <algorithm>
#include <sstream>
#include <system_error>

#include "core/geometry/angles.h"
#include "core/geometry/quaternion.h"
#include "sim/io/scenario/scenario_sections.h"

namespace asr::sim::scenario_io {
namespace {

constexpr double kUnitTolerance = 1e-3;

bool markBefore(const YAML::Mark& a, const YAML::Mark& b) {
  return a.line != b.line ? a.line < b.line : a.column < b.column;
}

std::string formatPoint(const Eigen::Vector3d& p, bool with_z) {
  std::ostringstream s;
  s << '(' << formatNumber(p.x()) << ", " << formatNumber(p.y());
  if (with_z) s << ", " << formatNumber(p.z());
  s << ')';
  return s.str();
}

}  // namespace

std::vector<std::string> withPoseKeys(std::vector<std::string> keys) {
  for (const char* k : {"position", "yaw", "rpy", "orientation"}) keys.emplace_back(k);
  return keys;
}

std::optional<Eigen::Quaterniond> readOrientation(Context& ctx, MapReader& map) {
  std::vector<YamlField> given;
  for (const char* k : {"yaw", "rpy", "orientation"})
    if (auto f = map.get(k)) given.push_back(*f);
  if (given.empty()) return Eigen::Quaterniond::Identity();
  if (given.size() > 1) {
    std::sort(given.begin(), given.end(),
              [](const YamlField& a, const YamlField& b) { return markBefore(a.mark, b.mark); });
    for (std::size_t i = 1; i < given.size(); ++i)
      ctx.reader.error(given[i],
                       "more than one orientation given; use only one of yaw, rpy, "
                       "orientation");
    return std::nullopt;
  }
  const YamlField& f = given.front();
  const std::string key = f.path.substr(f.path.rfind('.') + 1);
  if (key == "yaw") {
    const auto yaw = ctx.reader.number(f);
    if (!yaw) return std::nullopt;
    return Eigen::Quaterniond(Eigen::AngleAxisd(degToRad(*yaw), Eigen::Vector3d::UnitZ()));
  }
  if (key == "rpy") {
    const auto rpy = ctx.reader.numbers(f, {3});
    if (!rpy) return std::nullopt;
    return quaternionFromRpy(degToRad((*rpy)[0]), degToRad((*rpy)[1]), degToRad((*rpy)[2]));
  }
  const auto wxyz = ctx.reader.numbers(f, {4});
  if (!wxyz) return std::nullopt;
  if (!isUnitQuaternion(*wxyz, kUnitTolerance)) {
    ctx.reader.error(f,
                     "must be a unit quaternion [w, x, y, z] (norm within 1e-3 of 1), "
                     "got norm " +
                         formatNumber(wxyz->norm()));
    return std::nullopt;
  }
  // Accepted within the tolerance; made exactly unit so that rotations stay orthonormal.
  return Eigen::Quaterniond((*wxyz)[0], (*wxyz)[1], (*wxyz)[2], (*wxyz)[3]).normalized();
}

std::optional<Pose3> readPose(Context& ctx, MapReader& map, bool planar_allowed) {
  std::optional<Eigen::VectorXd> position;
  if (const auto f = map.require("position"))
    position = planar_allowed ? ctx.reader.numbers(*f, {2, 3}) : ctx.reader.numbers(*f, {3});
  const auto orientation = readOrientation(ctx, map);
  if (!position || !orientation) return std::nullopt;
  const Eigen::Vector3d p(position->x(), position->y(),
                          position->size() == 3 ? (*position)[2] : 0.0);
  return makePose(p, *orientation);
}

std::optional<Rgba> readColor(Context& ctx, const YamlField& field) {
  const auto c = ctx.reader.numbers(field, {3, 4}, NumberRange::unitInterval());
  if (!c) return std::nullopt;
  Rgba rgba;
  rgba.r = static_cast<float>((*c)[0]);
  rgba.g = static_cast<float>((*c)[1]);
  rgba.b = static_cast<float>((*c)[2]);
  if (c->size() == 4) rgba.a = static_cast<float>((*c)[3]);
  return rgba;
}

std::optional<std::string> readExistingFile(Context& ctx, const YamlField& field,
                                            const std::string& what) {
  const auto text = ctx.reader.string(field);
  if (!text) return std::nullopt;
  std::filesystem::path p(*text);
  if (p.is_relative()) p = ctx.base_dir / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    ctx.reader.error(field, what + " not found: " + p.string());
    return std::nullopt;
  }
  return p.string();
}

void checkInsideRoom(Context& ctx, const YamlField& field, const Eigen::Vector3d& point,
                     bool check_z, const std::string& what) {
  if (!ctx.room) return;
  const Eigen::Vector3d& r = *ctx.room;
  const bool inside = point.x() >= 0 && point.x() <= r.x() && point.y() >= 0 &&
                      point.y() <= r.y() && (!check_z || (point.z() >= 0 && point.z() <= r.z()));
  if (inside) return;
  std::string room = "[0, " + formatNumber(r.x()) + "] x [0, " + formatNumber(r.y()) + "]";
  if (check_z) room += " x [0, " + formatNumber(r.z()) + "]";
  ctx.reader.error(field,
                   what + " " + formatPoint(point, check_z) + " is outside the room " + room);
}

void checkObjectType(Context& ctx, const YamlField& field, const std::string& type) {
  if (!ctx.type_names) return;
  const auto& names = *ctx.type_names;
  if (std::find(names.begin(), names.end(), type) != names.end()) return;
  ctx.reader.error(field, "unknown object type '" + type + "'" + didYouMean(type, names));
}

void checkUnique(Context& ctx, const YamlField& field, const std::string& key,
                 const std::string& description, std::vector<std::pair<std::string, int>>& seen) {
  for (const auto& [other, line] : seen) {
    if (other == key) {
      ctx.reader.error(field, "duplicate " + description + " (first given on line " +
                                  std::to_string(line) + ")");
      return;
    }
  }
  seen.emplace_back(key, field.mark.line + 1);
}

}  // namespace asr::sim::scenario_io
