#include "core/world/furniture_geometry.h"

#include <cmath>

namespace asr {
namespace {

constexpr double kTableTop = 0.04;
constexpr double kLeg = 0.05;
constexpr double kLegInset = 0.05;
constexpr double kPanel = 0.02;

// A part whose centre `c_F` and size are given in the furniture frame F.
SolidPart part(const Furniture& f, const Eigen::Vector3d& c_F, const Eigen::Vector3d& size) {
  SolidPart p;
  p.owner = f.name;
  p.box.X_WB = f.X_WF * Eigen::Translation3d(c_F);
  p.box.size = size;
  p.color = f.color;
  return p;
}

void addTable(const Furniture& f, std::vector<SolidPart>& out) {
  const Eigen::Vector3d s = f.size;
  out.push_back(part(f, {0, 0, s.z() - kTableTop / 2}, {s.x(), s.y(), kTableTop}));
  const double leg_height = s.z() - kTableTop;
  const double dx = s.x() / 2 - kLegInset - kLeg / 2;
  const double dy = s.y() / 2 - kLegInset - kLeg / 2;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      out.push_back(part(f, {sx * dx, sy * dy, leg_height / 2}, {kLeg, kLeg, leg_height}));
}

// A shelf opens towards its +x side; the back panel is at -x.
void addShelf(const Furniture& f, std::vector<SolidPart>& out) {
  const Eigen::Vector3d s = f.size;
  for (double sy : {-1.0, 1.0})
    out.push_back(part(f, {0, sy * (s.y() - kPanel) / 2, s.z() / 2}, {s.x(), kPanel, s.z()}));
  out.push_back(part(f, {-(s.x() - kPanel) / 2, 0, s.z() / 2}, {kPanel, s.y(), s.z()}));
  const Eigen::Vector3d board(s.x(), s.y() - 2 * kPanel, kPanel);
  for (double level : f.shelf_levels) {
    const double z = std::min(level, s.z()) - kPanel / 2;
    out.push_back(part(f, {0, 0, z}, board));
  }
  out.push_back(part(f, {0, 0, s.z() - kPanel / 2}, board));
}

// A rack's twelve edges: bars of 1 cm inside its bounding box, the bottom ones on its frame's
// floor (the surface it stands on).
void addRack(const Furniture& f, std::vector<SolidPart>& out) {
  const Eigen::Vector3d s = f.size;
  const Eigen::Vector3d h = (s - Eigen::Vector3d::Constant(kRackBar)) / 2;  // bar centres' offsets
  for (double a : {-1.0, 1.0})
    for (double b : {-1.0, 1.0}) {
      out.push_back(part(f, {a * h.x(), b * h.y(), s.z() / 2}, {kRackBar, kRackBar, s.z()}));
      const double z = b < 0 ? kRackBar / 2 : s.z() - kRackBar / 2;
      out.push_back(part(f, {a * h.x(), 0, z}, {kRackBar, s.y(), kRackBar}));
      out.push_back(part(f, {0, a * h.y(), z}, {s.x(), kRackBar, kRackBar}));
    }
}

}  // namespace

std::vector<SolidPart> furnitureParts(const Furniture& f) {
  std::vector<SolidPart> out;
  switch (f.kind) {
    case FurnitureKind::Box:
      out.push_back(part(f, {0, 0, f.size.z() / 2}, f.size));
      break;
    case FurnitureKind::Table:
      addTable(f, out);
      break;
    case FurnitureKind::Shelf:
      addShelf(f, out);
      break;
    case FurnitureKind::Rack:
      addRack(f, out);
      break;
    case FurnitureKind::Mesh:
      break;
  }
  return out;
}

std::vector<SolidPart> wallParts(const World& world) {
  std::vector<SolidPart> out;
  const Rgba wall_color{0.85f, 0.85f, 0.82f, 1.0f};
  auto add = [&](const std::string& name, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 double thickness, double height) {
    const Eigen::Vector2d d = b - a;
    const Eigen::Vector2d mid = (a + b) / 2;
    SolidPart p;
    p.owner = name;
    p.box.X_WB = makePlanarPose(mid.x(), mid.y(), std::atan2(d.y(), d.x()), height / 2);
    p.box.size = Eigen::Vector3d(d.norm(), thickness, height);
    p.color = wall_color;
    out.push_back(p);
  };
  if (world.boundary_walls) {
    const double x = world.room_size.x(), y = world.room_size.y(), h = world.room_size.z();
    const double t = world.wall_thickness;
    // Walls stand just outside the room so the whole [0, x] x [0, y] floor stays free.
    add("wall_south", {-t, -t / 2}, {x + t, -t / 2}, t, h);
    add("wall_north", {-t, y + t / 2}, {x + t, y + t / 2}, t, h);
    add("wall_west", {-t / 2, 0}, {-t / 2, y}, t, h);
    add("wall_east", {x + t / 2, 0}, {x + t / 2, y}, t, h);
  }
  for (std::size_t i = 0; i < world.walls.size(); ++i) {
    const auto& w = world.walls[i];
    add("wall_" + std::to_string(i), w.from, w.to, w.thickness, w.height);
  }
  return out;
}

std::vector<SolidPart> staticSolidParts(const World& world) {
  std::vector<SolidPart> out = wallParts(world);
  for (const auto& f : world.furniture) {
    auto parts = furnitureParts(f);
    out.insert(out.end(), parts.begin(), parts.end());
  }
  return out;
}

}  // namespace asr
