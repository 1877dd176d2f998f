#include <algorithm>

#include "core/geometry/angles.h"
#include "sim/io/scenario/scenario_sections.h"

namespace asr::sim::scenario_io {
namespace {

constexpr double kLimitTolerance = 1e-9;  // rad: a start exactly at a limit is within it

void checkWithin(Context& ctx, const YamlField& field, double value, double min, double max,
                 const std::string& what) {
  if (value >= min - kLimitTolerance && value <= max + kLimitTolerance) return;
  ctx.reader.error(field, "must be within the PTU's " + what + " limits [" +
                              formatNumber(radToDeg(min)) + ", " + formatNumber(radToDeg(max)) +
                              "] deg, got " + field.node.Scalar());
}

std::optional<RobotStart> readRobotStart(Context& ctx, const YamlField& field, const Robot& robot) {
  MapReader m(ctx.reader, field, {"x", "y", "heading", "pan", "tilt"});
  if (!m.valid()) return std::nullopt;
  const std::size_t errors_before = ctx.reader.sink().size();
  RobotStart start;
  const auto x = m.requiredNumber("x");
  const auto y = m.requiredNumber("y");
  start.heading = wrapToPi(m.degrees("heading", 0.0));
  start.pan = m.degrees("pan", 0.0);
  start.tilt = m.degrees("tilt", 0.0);
  if (x && y) {
    start.x = *x;
    start.y = *y;
    checkInsideRoom(ctx, *m.get("x"), Eigen::Vector3d(*x, *y, 0.0), false, "robot start");
  }
  if (ctx.ptu_valid) {
    if (const auto pan = m.get("pan"))
      checkWithin(ctx, *pan, start.pan, robot.ptu.pan_min, robot.ptu.pan_max, "pan");
    if (const auto tilt = m.get("tilt"))
      checkWithin(ctx, *tilt, start.tilt, robot.ptu.tilt_min, robot.ptu.tilt_max, "tilt");
  }
  if (ctx.reader.sink().size() != errors_before) return std::nullopt;
  return start;
}

std::optional<PlacedObject> readPlacedObject(Context& ctx, const YamlField& field,
                                             std::vector<std::pair<std::string, int>>& seen) {
  MapReader m(ctx.reader, field, withPoseKeys({"type", "id"}));
  if (!m.valid()) return std::nullopt;
  PlacedObject object;
  const auto type = m.requiredString("type");
  object.id = m.string("id", "0");
  if (type) {
    object.type = *type;
    checkObjectType(ctx, *m.get("type"), *type);
    checkUnique(ctx, field, object.type + "\n" + object.id,
                "object (type '" + object.type + "', id '" + object.id + "') in this constellation",
                seen);
  }
  const auto pose = readPose(ctx, m, false);
  if (pose) checkInsideRoom(ctx, *m.get("position"), pose->translation(), true, "position");
  if (!type || !pose) return std::nullopt;
  object.X_WO = *pose;
  return object;
}

// `present: [SCENE, ...]`: names of the scenario's scenes, each at most once.
std::vector<std::string> readPresentScenes(Context& ctx, const YamlField& field) {
  std::vector<std::string> present;
  const auto items = ctx.reader.list(field);
  if (!items) return present;
  const std::vector<std::string> names = ctx.scene_names.value_or(std::vector<std::string>{});
  std::vector<std::pair<std::string, int>> seen;
  for (const auto& item : *items) {
    const auto name = ctx.reader.string(item);
    if (!name) continue;
    if (std::find(names.begin(), names.end(), *name) == names.end()) {
      ctx.reader.error(item, "unknown scene '" + *name + "'" + didYouMean(*name, names, true));
      continue;
    }
    checkUnique(ctx, item, *name, "scene '" + *name + "' in present", seen);
    present.push_back(*name);
  }
  return present;
}

std::optional<Constellation> readConstellation(Context& ctx, const YamlField& field,
                                               const Robot& robot,
                                               std::vector<std::pair<std::string, int>>& numbers) {
  MapReader m(ctx.reader, field, {"number", "description", "robot_start", "objects", "present"});
  if (!m.valid()) return std::nullopt;
  const std::size_t errors_before = ctx.reader.sink().size();
  Constellation c;
  if (const auto f = m.require("number")) {
    if (const auto n =
            ctx.reader.integer(*f, 1, std::numeric_limits<int>::max(), "a positive integer")) {
      c.number = static_cast<int>(*n);
      checkUnique(ctx, *f, std::to_string(c.number),
                  "constellation number " + std::to_string(c.number), numbers);
    }
  }
  c.description = m.string("description", "");
  if (const auto f = m.require("robot_start")) {
    if (const auto start = readRobotStart(ctx, *f, robot)) c.robot_start = *start;
  }
  if (const auto f = m.require("objects")) {
    if (const auto items = ctx.reader.list(*f)) {
      std::vector<std::pair<std::string, int>> seen;
      for (const auto& item : *items)
        if (auto object = readPlacedObject(ctx, item, seen)) c.objects.push_back(*object);
    }
  }
  if (const auto f = m.get("present"))
    c.present_scenes = readPresentScenes(ctx, *f);
  else
    c.present_scenes = ctx.scene_names.value_or(std::vector<std::string>{});
  if (ctx.reader.sink().size() != errors_before) return std::nullopt;
  return c;
}

}  // namespace

std::vector<Constellation> readConstellations(Context& ctx, const YamlField& field,
                                              const Robot& robot) {
  std::vector<Constellation> constellations;
  const auto items = ctx.reader.list(field);
  if (!items) return constellations;
  if (items->empty()) ctx.reader.error(field, "at least one constellation is needed");
  std::vector<std::pair<std::string, int>> numbers;
  for (const auto& item : *items)
    if (auto c = readConstellation(ctx, item, robot, numbers)) constellations.push_back(*c);
  return constellations;
}

}  // namespace asr::sim::scenario_io
