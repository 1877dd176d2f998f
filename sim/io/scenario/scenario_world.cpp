#include "sim/io/scenario/scenario_sections.h"

namespace asr::sim::scenario_io {
namespace {

const std::vector<std::string> kFurnitureKinds = {"box", "table", "shelf", "rack", "mesh"};

std::optional<FurnitureKind> parseKind(Context& ctx, const YamlField& field) {
  const auto name = ctx.reader.string(field);
  if (!name) return std::nullopt;
  if (*name == "box") return FurnitureKind::Box;
  if (*name == "table") return FurnitureKind::Table;
  if (*name == "shelf") return FurnitureKind::Shelf;
  if (*name == "rack") return FurnitureKind::Rack;
  if (*name == "mesh") return FurnitureKind::Mesh;
  ctx.reader.error(
      field, "unknown furniture kind '" + *name + "'" + didYouMean(*name, kFurnitureKinds, true));
  return std::nullopt;
}

std::optional<WallSegment> readWall(Context& ctx, const YamlField& field, const World& world) {
  MapReader m(ctx.reader, field, {"from", "to", "thickness", "height"});
  if (!m.valid()) return std::nullopt;
  WallSegment wall;
  wall.thickness = m.number("thickness", world.wall_thickness, NumberRange::positive());
  wall.height = m.number("height", world.room_size.z(), NumberRange::positive());
  const auto from_field = m.require("from");
  const auto to_field = m.require("to");
  const auto from = from_field ? ctx.reader.numbers(*from_field, {2}) : std::nullopt;
  const auto to = to_field ? ctx.reader.numbers(*to_field, {2}) : std::nullopt;
  if (!from || !to) return std::nullopt;
  wall.from = *from;
  wall.to = *to;
  checkInsideRoom(ctx, *from_field, Eigen::Vector3d(wall.from.x(), wall.from.y(), 0), false,
                  "wall end");
  checkInsideRoom(ctx, *to_field, Eigen::Vector3d(wall.to.x(), wall.to.y(), 0), false, "wall end");
  if (wall.from == wall.to) {
    ctx.reader.error(*to_field, "wall has zero length ('to' equals 'from')");
    return std::nullopt;
  }
  return wall;
}

std::optional<Furniture> readFurniture(Context& ctx, const YamlField& field,
                                       std::vector<std::pair<std::string, int>>& names) {
  MapReader m(ctx.reader, field, withPoseKeys({"name", "kind", "size", "levels", "mesh", "color"}));
  if (!m.valid()) return std::nullopt;
  Furniture f;
  bool ok = true;
  if (const auto name = m.requiredString("name")) {
    f.name = *name;
    checkUnique(ctx, *m.get("name"), *name, "furniture name '" + *name + "'", names);
  } else {
    ok = false;
  }
  std::optional<FurnitureKind> kind = FurnitureKind::Box;
  const auto kind_field = m.get("kind");
  if (kind_field) kind = parseKind(ctx, *kind_field);
  if (const auto pose = readPose(ctx, m, true)) {
    f.X_WF = *pose;
    checkInsideRoom(ctx, *m.get("position"), pose->translation(), false, "position");
  } else {
    ok = false;
  }
  if (const auto color = m.get("color")) {
    const auto c = readColor(ctx, *color);
    ok = ok && c.has_value();
    f.color = c.value_or(f.color);
  }
  if (!kind) return std::nullopt;
  f.kind = *kind;

  // The kind decides which of size / mesh / levels are required, allowed or forbidden.
  const std::string kind_name = kind_field ? kind_field->node.Scalar() : "box";
  bool size_valid = false;
  if (f.kind == FurnitureKind::Mesh) {
    if (const auto size = m.get("size")) {
      ctx.reader.error(*size, "not allowed for kind mesh (the mesh gives the size)");
      ok = false;
    }
    if (const auto mesh = m.require("mesh")) {
      const auto path = readExistingFile(ctx, *mesh, "mesh file");
      ok = ok && path.has_value();
      f.mesh_path = path.value_or("");
    } else {
      ok = false;
    }
  } else {
    if (const auto mesh = m.get("mesh")) {
      ctx.reader.error(*mesh, "only allowed for kind mesh, not " + kind_name);
      ok = false;
    }
    if (const auto size = m.require("size")) {
      const auto s = ctx.reader.numbers(*size, {3}, NumberRange::positive());
      ok = ok && s.has_value();
      size_valid = s.has_value();
      if (s) f.size = *s;
    } else {
      ok = false;
    }
  }
  if (const auto levels = m.get("levels")) {
    if (f.kind != FurnitureKind::Shelf) {
      ctx.reader.error(*levels, "only allowed for kind shelf, not " + kind_name);
      return std::nullopt;
    }
    const auto items = ctx.reader.list(*levels);
    if (!items) return std::nullopt;
    // Without a valid size the height is unknown; the size error is reported already.
    const NumberRange range =
        size_valid ? NumberRange::leftOpen(0.0, f.size.z()) : NumberRange::positive();
    for (const auto& item : *items) {
      const auto level = ctx.reader.number(item, range);
      ok = ok && level.has_value();
      if (level) f.shelf_levels.push_back(*level);
    }
  }
  if (!ok) return std::nullopt;
  return f;
}

}  // namespace

World readWorld(Context& ctx, const YamlField& field) {
  World world;
  MapReader m(
      ctx.reader, field,
      {"room", "boundary_walls", "wall_thickness", "walls", "furniture", "objects_may_overlap"});
  if (!m.valid()) return world;
  if (const auto room_field = m.require("room")) {
    MapReader room(ctx.reader, *room_field, {"size"});
    if (const auto size = room.require("size")) {
      if (const auto s = ctx.reader.numbers(*size, {3}, NumberRange::positive())) {
        world.room_size = *s;
        ctx.room = world.room_size;
      }
    }
  }
  world.boundary_walls = m.boolean("boundary_walls", world.boundary_walls);
  world.wall_thickness = m.number("wall_thickness", world.wall_thickness, NumberRange::positive());
  world.objects_may_overlap = m.boolean("objects_may_overlap", world.objects_may_overlap);

  if (const auto walls = m.get("walls")) {
    if (const auto items = ctx.reader.list(*walls))
      for (const auto& item : *items)
        if (auto wall = readWall(ctx, item, world)) world.walls.push_back(*wall);
  }
  if (const auto furniture = m.get("furniture")) {
    if (const auto items = ctx.reader.list(*furniture)) {
      std::vector<std::pair<std::string, int>> names;
      for (const auto& item : *items)
        if (auto f = readFurniture(ctx, item, names)) world.furniture.push_back(std::move(*f));
    }
  }
  return world;
}

}  // namespace asr::sim::scenario_io
