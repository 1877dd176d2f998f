#include "core/evaluation/object_moves.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "core/evaluation/seeded_draws.h"
#include "core/world/support_inference.h"

namespace asr::evaluation {
namespace {

// The four corners of an object's footprint in world xy: a `size` type's xy extent about its
// origin; a `box` type's box face across its axis nearest to the world's vertical (the
// original's objects have -y up), through the box's centre.
std::array<Eigen::Vector2d, 4> footprint(const ObjectType& type, const PlacedObject& o) {
  std::array<Eigen::Vector2d, 4> corners;
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  if (!type.box) {
    const Eigen::Vector2d h = type.size.head<2>() / 2;
    for (int i = 0; i < 4; ++i)
      corners[i] = (o.X_WO * Eigen::Vector3d(sx[i] * h.x(), sy[i] * h.y(), 0.0)).head<2>();
    return corners;
  }
  const Eigen::Vector3d up_O = o.X_WO.linear().transpose() * Eigen::Vector3d::UnitZ();
  int up = 0;
  up_O.cwiseAbs().maxCoeff(&up);
  const int u = (up + 1) % 3, v = (up + 2) % 3;
  const Eigen::Vector3d c = type.box->center(), h = type.box->sizes() / 2;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d p_O = c;
    p_O[u] += sx[i] * h[u];
    p_O[v] += sy[i] * h[v];
    corners[i] = (o.X_WO * p_O).head<2>();
  }
  return corners;
}

// The heights an object spans in the world: a `size` type from its origin up, a `box` type its
// box's.
std::pair<double, double> heights(const ObjectType& type, const PlacedObject& o) {
  if (!type.box) {
    const double z = o.X_WO.translation().z();
    return {z, z + type.size.z()};
  }
  const Eigen::AlignedBox3d b = worldBox(*type.box, o.X_WO);
  return {b.min().z(), b.max().z()};
}

// The point p of world xy in the surface's frame S.
Eigen::Vector2d inSurface(const SupportSurface& surface, const Eigen::Vector2d& p_W) {
  const Eigen::Vector3d p_S =
      surface.X_WS.inverse() * Eigen::Vector3d(p_W.x(), p_W.y(), surface.X_WS.translation().z());
  return p_S.head<2>();
}

bool insideRect(const Eigen::Vector2d& p_S, const Eigen::Vector2d& size, double tolerance) {
  return std::abs(p_S.x()) <= size.x() / 2 + tolerance &&
         std::abs(p_S.y()) <= size.y() / 2 + tolerance;
}

// Turned by `yaw` about the vertical through `centre_W`, then shifted by `shift_W` (world xy).
PlacedObject moved(const PlacedObject& o, const Eigen::Vector2d& centre_W, double yaw,
                   const Eigen::Vector2d& shift_W) {
  const Eigen::AngleAxisd turn(yaw, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d p = o.X_WO.translation();
  const Eigen::Vector2d offset =
      (turn * Eigen::Vector3d(p.x() - centre_W.x(), p.y() - centre_W.y(), 0.0)).head<2>();
  PlacedObject out = o;
  out.X_WO.linear() = turn.toRotationMatrix() * o.X_WO.linear();
  out.X_WO.translation() = Eigen::Vector3d(centre_W.x() + offset.x() + shift_W.x(),
                                           centre_W.y() + offset.y() + shift_W.y(), p.z());
  return out;
}

struct Placement {
  const Scenario& s;
  const std::vector<SupportSurface> surfaces;
  std::vector<const ObjectType*> types;
  std::vector<std::optional<int>> surface_of;  // per object
  std::vector<bool> starts_on_surface;         // footprint fully on it in the constellation

  Placement(const Scenario& scenario, const Constellation& c)
      : s(scenario), surfaces(supportSurfaces(scenario.world)) {
    for (const PlacedObject& o : c.objects) {
      const ObjectType* t = s.findType(o.type);
      if (t == nullptr) throw std::invalid_argument("unknown object type '" + o.type + "'");
      types.push_back(t);
      surface_of.push_back(standingSurface(surfaces, *t, o));
      starts_on_surface.push_back(surface_of.back() &&
                                  footprintOnSurface(surfaces[*surface_of.back()], *t, o));
    }
  }

  // Object i at pose o stays where it may: its footprint on its surface (or, if it overhung the
  // surface's edge to begin with, its origin over it), or inside the room for objects on no
  // surface.
  bool staysOnItsSurface(std::size_t i, const PlacedObject& o) const {
    if (!surface_of[i]) {
      const Eigen::Vector3d p = o.X_WO.translation();
      return p.x() >= 0 && p.y() >= 0 && p.x() <= s.world.room_size.x() &&
             p.y() <= s.world.room_size.y();
    }
    const SupportSurface& surface = surfaces[*surface_of[i]];
    if (starts_on_surface[i]) return footprintOnSurface(surface, *types[i], o);
    const Eigen::Vector3d c_O =
        types[i]->box ? Eigen::Vector3d(types[i]->box->center()) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d over = o.X_WO * c_O;
    return insideRect(inSurface(surface, over.head<2>()), surface.size, 0.0);
  }

  bool overlapsAnother(const std::vector<PlacedObject>& objects, std::size_t i) const {
    for (std::size_t j = 0; j < objects.size(); ++j)
      if (j != i && objectsOverlap(*types[i], objects[i], *types[j], objects[j])) return true;
    return false;
  }

  // The groups: the objects on each surface (surface order), then every object on none alone.
  std::vector<std::vector<std::size_t>> groups() const {
    std::vector<std::vector<std::size_t>> out;
    for (std::size_t k = 0; k < surfaces.size(); ++k) {
      std::vector<std::size_t> members;
      for (std::size_t i = 0; i < surface_of.size(); ++i)
        if (surface_of[i] && *surface_of[i] == static_cast<int>(k)) members.push_back(i);
      if (!members.empty()) out.push_back(members);
    }
    for (std::size_t i = 0; i < surface_of.size(); ++i)
      if (!surface_of[i]) out.push_back({i});
    return out;
  }

  std::string groupName(const std::vector<std::size_t>& members, const Constellation& c) const {
    const std::size_t first = members.front();
    if (surface_of[first]) return surfaces[*surface_of[first]].furniture;
    return c.objects[first].type + "/" + c.objects[first].id;
  }
};

Eigen::Vector2d centroid(const std::vector<PlacedObject>& objects,
                         const std::vector<std::size_t>& members) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (std::size_t i : members) sum += objects[i].X_WO.translation().head<2>();
  return sum / static_cast<double>(members.size());
}

// Moves `members` together (turn about their centroid, then shift) until they all stay on their
// surfaces and clear of every other object. False after max_tries draws.
bool moveGroup(const Placement& p, std::vector<PlacedObject>& objects,
               const std::vector<std::size_t>& members, const FamilyAmplitude& a,
               std::mt19937_64& rng, int max_tries) {
  const Eigen::Vector2d centre = centroid(objects, members);
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    const Eigen::Vector2d shift = uniformInDisc(rng, a.shift_m);
    const double yaw = signedAngle(rng, a.turn_min_rad, a.turn_max_rad);
    std::vector<PlacedObject> trial = objects;
    for (std::size_t i : members) trial[i] = moved(objects[i], centre, yaw, shift);
    bool ok = true;
    for (std::size_t i : members)
      ok = ok && p.staysOnItsSurface(i, trial[i]) && !p.overlapsAnother(trial, i);
    if (ok) {
      objects = std::move(trial);
      return true;
    }
  }
  return false;
}

}  // namespace

std::optional<int> standingSurface(const std::vector<SupportSurface>& surfaces,
                                   const PlacedObject& object) {
  std::optional<int> best;
  const Eigen::Vector3d p = object.X_WO.translation();
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const SupportSurface& surface = surfaces[k];
    const double height = surface.X_WS.translation().z();
    if (std::abs(p.z() - height) > kStandingTolerance) continue;
    if (!insideRect(inSurface(surface, p.head<2>()), surface.size, kStandingTolerance)) continue;
    if (!best || height < surfaces[*best].X_WS.translation().z()) best = static_cast<int>(k);
  }
  return best;
}

std::optional<int> standingSurface(const std::vector<SupportSurface>& surfaces,
                                   const ObjectType& type, const PlacedObject& object) {
  if (!type.box) return standingSurface(surfaces, object);
  // the box's lowest point stands on the surface, its centre is over it
  const Eigen::AlignedBox3d b = worldBox(*type.box, object.X_WO);
  PlacedObject base = object;
  base.X_WO.translation() = Eigen::Vector3d(b.center().x(), b.center().y(), b.min().z());
  return standingSurface(surfaces, base);
}

bool footprintOnSurface(const SupportSurface& surface, const ObjectType& type,
                        const PlacedObject& object) {
  for (const Eigen::Vector2d& corner : footprint(type, object))
    if (!insideRect(inSurface(surface, corner), surface.size, 1e-9)) return false;
  return true;
}

bool objectsOverlap(const ObjectType& type_a, const PlacedObject& a, const ObjectType& type_b,
                    const PlacedObject& b) {
  const auto [za, ta] = heights(type_a, a);
  const auto [zb, tb] = heights(type_b, b);
  if (ta <= zb || tb <= za) return false;
  const auto ca = footprint(type_a, a), cb = footprint(type_b, b);
  // Separating axes: the edge normals of both rectangles.
  for (const auto* poly : {&ca, &cb}) {
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector2d edge = (*poly)[e + 1] - (*poly)[e];
      const Eigen::Vector2d axis(-edge.y(), edge.x());
      double lo_a = INFINITY, hi_a = -INFINITY, lo_b = INFINITY, hi_b = -INFINITY;
      for (const auto& q : ca)
        lo_a = std::min(lo_a, axis.dot(q)), hi_a = std::max(hi_a, axis.dot(q));
      for (const auto& q : cb)
        lo_b = std::min(lo_b, axis.dot(q)), hi_b = std::max(hi_b, axis.dot(q));
      if (hi_a <= lo_b || hi_b <= lo_a) return false;
    }
  }
  return true;
}

MovedObjects moveObjects(const Scenario& s, const Constellation& c, Family family,
                         const FamilyAmplitude& amplitude, std::mt19937_64& rng, int max_tries) {
  const Placement p(s, c);
  MovedObjects out;
  std::vector<PlacedObject> objects = c.objects;
  switch (family) {
    case Family::Start:
    case Family::Blind:
      break;
    case Family::Presence:
      throw std::invalid_argument(
          "moveObjects: presence takes objects from constellations (core/evaluation/"
          "presence_draw.h)");
    case Family::Drop:
      throw std::invalid_argument(
          "moveObjects: drop is placed with physics (sim/evaluation/drop_placement.h)");
    case Family::Shift:
      for (std::size_t i = 0; i < objects.size(); ++i) {
        if (!moveGroup(p, objects, {i}, amplitude, rng, max_tries)) {
          out.failure = "no shift of " + objects[i].type + "/" + objects[i].id + " in " +
                        std::to_string(max_tries) + " draws kept it on its surface and clear";
          return out;
        }
      }
      break;
    case Family::Group:
      for (const auto& members : p.groups()) {
        if (!moveGroup(p, objects, members, amplitude, rng, max_tries)) {
          out.failure = "no move of the group on " + p.groupName(members, c) + " in " +
                        std::to_string(max_tries) + " draws kept it on its surface and clear";
          return out;
        }
      }
      break;
    case Family::Rotate: {
      const auto groups = p.groups();
      if (groups.empty()) break;
      const auto& members = groups[uniformIndex(rng, static_cast<int>(groups.size()))];
      out.moved_group = p.groupName(members, c);
      const FamilyAmplitude turn_only{0.0, amplitude.turn_min_rad, amplitude.turn_max_rad};
      if (!moveGroup(p, objects, members, turn_only, rng, max_tries)) {
        out.failure = "no turn of the group on " + out.moved_group + " in " +
                      std::to_string(max_tries) + " draws kept it on its surface and clear";
        return out;
      }
      break;
    }
  }
  out.objects = std::move(objects);
  return out;
}

}  // namespace asr::evaluation
