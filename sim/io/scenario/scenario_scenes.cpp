#include "sim/io/scenario/demonstration_generators.h"
#include "sim/io/scenario/scenario_sections.h"

namespace asr::sim::scenario_io {
namespace {

std::optional<std::vector<Pose3>> readListedTrajectory(Context& ctx, const YamlField& field) {
  const auto items = ctx.reader.list(field);
  if (!items) return std::nullopt;
  if (items->empty()) {
    ctx.reader.error(field, "a trajectory needs at least one pose");
    return std::nullopt;
  }
  std::vector<Pose3> poses;
  bool ok = true;
  for (const auto& item : *items) {
    MapReader m(ctx.reader, item, withPoseKeys({}));
    if (!m.valid()) {
      ok = false;
      continue;
    }
    const auto pose = readPose(ctx, m, false);
    if (!pose) {
      ok = false;
      continue;
    }
    checkInsideRoom(ctx, *m.get("position"), pose->translation(), true, "position");
    poses.push_back(*pose);
  }
  if (!ok) return std::nullopt;
  return poses;
}

std::optional<std::vector<Pose3>> readSlideSquare(Context& ctx, const YamlField& field) {
  MapReader m(ctx.reader, field, withPoseKeys({"side", "samples", "heights", "phase"}));
  if (!m.valid()) return std::nullopt;
  SlideSquare rule;
  const auto centre = readPose(ctx, m, false);
  const auto side = m.requiredNumber("side", NumberRange::positive());
  std::optional<long long> samples;
  if (const auto f = m.require("samples"))
    samples = ctx.reader.integer(*f, 1, 1000000, "a positive integer (at most 1000000)");
  bool ok = centre && side && samples;
  if (const auto f = m.get("phase")) {
    const auto phase =
        ctx.reader.integer(*f, 0, samples ? *samples - 1 : 999999, "an integer in [0, samples)");
    ok = ok && phase.has_value();
    if (phase) rule.phase = static_cast<int>(*phase);
  }
  if (const auto heights = m.get("heights")) {
    if (const auto items = ctx.reader.list(*heights)) {
      if (items->empty()) {
        ctx.reader.error(*heights, "must not be empty when given");
        ok = false;
      }
      for (const auto& item : *items) {
        const auto h = ctx.reader.number(item);
        ok = ok && h.has_value();
        if (h) rule.heights.push_back(*h);
      }
      if (samples && rule.heights.size() > static_cast<std::size_t>(*samples)) {
        ctx.reader.error(*heights, "more heights (" + std::to_string(rule.heights.size()) +
                                       ") than samples (" + std::to_string(*samples) + ")");
        ok = false;
      }
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  rule.X_WO_centre = *centre;
  rule.side = *side;
  rule.samples = static_cast<int>(*samples);
  std::vector<Pose3> poses = slideSquare(rule);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::size_t errors_before = ctx.reader.sink().size();
    checkInsideRoom(ctx, field, poses[i].translation(), true,
                    "sample " + std::to_string(i) + " at");
    if (ctx.reader.sink().size() != errors_before) return std::nullopt;  // one report suffices
  }
  return poses;
}

struct ReadObject {
  ObjectTrajectory trajectory;
  YamlField trajectory_field;  // where its poses came from, for the length check
};

std::optional<ReadObject> readSceneObject(Context& ctx, const YamlField& field,
                                          std::vector<std::pair<std::string, int>>& seen) {
  MapReader m(ctx.reader, field, {"type", "id", "trajectory", "slide_square"});
  if (!m.valid()) return std::nullopt;
  ObjectTrajectory t;
  bool ok = true;
  if (const auto type = m.requiredString("type")) {
    t.type = *type;
    checkObjectType(ctx, *m.get("type"), *type);
  } else {
    ok = false;
  }
  t.id = m.string("id", "0");
  if (ok)
    checkUnique(ctx, field, t.type + "\n" + t.id,
                "object (type '" + t.type + "', id '" + t.id + "') in this scene", seen);

  const auto listed = m.get("trajectory");
  const auto generated = m.get("slide_square");
  if (listed && generated) {
    ctx.reader.error(*generated, "give either 'trajectory' or 'slide_square', not both");
    return std::nullopt;
  }
  if (!listed && !generated) {
    ctx.reader.error(field, "missing 'trajectory' or 'slide_square'");
    return std::nullopt;
  }
  const YamlField& source = listed ? *listed : *generated;
  const auto poses = listed ? readListedTrajectory(ctx, source) : readSlideSquare(ctx, source);
  if (!ok || !poses) return std::nullopt;
  t.X_WO = *poses;
  return ReadObject{std::move(t), source};
}

std::optional<SceneDemonstration> readScene(Context& ctx, const YamlField& field,
                                            std::vector<std::pair<std::string, int>>& names) {
  MapReader m(ctx.reader, field, {"name", "objects", "recording"});
  if (!m.valid()) return std::nullopt;
  SceneDemonstration scene;
  bool ok = true;
  if (const auto name = m.requiredString("name")) {
    scene.name = *name;
    checkUnique(ctx, *m.get("name"), *name, "scene name '" + *name + "'", names);
  } else {
    ok = false;
  }
  const auto objects = m.get("objects");
  const auto recording = m.get("recording");
  if (objects && recording) {
    ctx.reader.error(*recording, "give either 'objects' or 'recording', not both");
    return std::nullopt;
  }
  if (!objects && !recording) {
    ctx.reader.error(field, "missing 'objects' or 'recording'");
    return std::nullopt;
  }
  if (recording) {
    MapReader r(ctx.reader, *recording, {"file", "pattern"});
    if (const auto file = r.require("file")) {
      const auto path = readExistingFile(ctx, *file, "recording file");
      ok = ok && path.has_value();
      scene.recording_path = path.value_or("");
    } else {
      ok = false;
    }
    const auto pattern = r.requiredString("pattern");
    ok = ok && r.valid() && pattern.has_value();
    scene.recording_pattern = pattern.value_or("");
    if (!ok) return std::nullopt;
    return scene;
  }

  const auto items = ctx.reader.list(*objects);
  if (!items) return std::nullopt;
  if (items->empty()) {
    ctx.reader.error(*objects, "a scene needs at least one object");
    return std::nullopt;
  }
  std::vector<std::pair<std::string, int>> seen;
  std::optional<ReadObject> first;
  for (const auto& item : *items) {
    auto object = readSceneObject(ctx, item, seen);
    if (!object) {
      ok = false;
      continue;
    }
    // All trajectories of a demonstration share its time steps.
    const std::size_t n = object->trajectory.X_WO.size();
    if (first && n != first->trajectory.X_WO.size()) {
      ctx.reader.error(object->trajectory_field,
                       "trajectory has " + std::to_string(n) + " poses but " +
                           first->trajectory_field.path + " has " +
                           std::to_string(first->trajectory.X_WO.size()) +
                           "; all trajectories of a scene must have equal length");
      ok = false;
    }
    if (!first) first = object;
    scene.trajectories.push_back(std::move(object->trajectory));
  }
  if (!ok) return std::nullopt;
  return scene;
}

}  // namespace

std::vector<SceneDemonstration> readScenes(Context& ctx, const YamlField& field) {
  std::vector<SceneDemonstration> scenes;
  const auto items = ctx.reader.list(field);
  if (!items) return scenes;
  std::vector<std::pair<std::string, int>> names;
  for (const auto& item : *items)
    if (auto scene = readScene(ctx, item, names)) scenes.push_back(std::move(*scene));
  // Constellations name scenes as they do types: against every name given, also of scenes with
  // other errors.
  std::vector<std::string> declared;
  for (const auto& [name, line] : names) declared.push_back(name);
  ctx.scene_names = declared;
  return scenes;
}

}  // namespace asr::sim::scenario_io
