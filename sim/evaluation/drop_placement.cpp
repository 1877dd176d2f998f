#include "sim/evaluation/drop_placement.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <Eigen/Geometry>

#include "core/common/random.h"
#include "core/evaluation/emplacement_family.h"
#include "core/evaluation/seeded_draws.h"
#include "core/world/support_inference.h"
#include "sim/physics/drop_world.h"

namespace asr::sim {
namespace {

using evaluation::uniformIn;

struct Top {
  std::string name;
  Eigen::AlignedBox3d bounds;
};

// One drop's draws, all made before any is tested, so that every try takes as many draws.
struct DropDraw {
  int furniture;
  Eigen::Vector3d ray_from;
  double yaw, tilt_direction, tilt, lift;
};

DropDraw drawDrop(const std::vector<Top>& tops, double height, std::mt19937_64& rng) {
  DropDraw d;
  d.furniture = evaluation::uniformIndex(rng, static_cast<int>(tops.size()));
  const Eigen::AlignedBox3d& b = tops[d.furniture].bounds;
  const double x = uniformIn(rng, b.min().x(), b.max().x());
  const double y = uniformIn(rng, b.min().y(), b.max().y());
  const double z = uniformIn(rng, b.min().z(), b.max().z() + height);
  d.ray_from = Eigen::Vector3d(x, y, z);
  d.yaw = uniformIn(rng, 0.0, 2.0 * kPi);
  d.tilt_direction = uniformIn(rng, 0.0, 2.0 * kPi);
  d.tilt = uniformIn(rng, 0.0, kDropTiltRad);
  d.lift = uniformIn(rng, kMinLift, kMaxLift);
  return d;
}

// `o` upright (its up axis on the vertical), turned and tilted as `d` says, its box's centre
// over `over_W` and its lowest point `d.lift` above it.
PlacedObject startPose(const PlacedObject& o, const ObjectType& type, const DropDraw& d,
                       const Eigen::Vector3d& over_W) {
  const Eigen::Matrix3d R_WO = o.X_WO.linear();
  const Eigen::Quaterniond upright =
      Eigen::Quaterniond::FromTwoVectors(R_WO * upAxis(o), Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d tilt_axis(std::cos(d.tilt_direction), std::sin(d.tilt_direction), 0.0);
  PlacedObject out = o;
  out.X_WO = Pose3::Identity();
  out.X_WO.linear() = (Eigen::AngleAxisd(d.tilt, tilt_axis) *
                       Eigen::AngleAxisd(d.yaw, Eigen::Vector3d::UnitZ()) * upright)
                          .toRotationMatrix() *
                      R_WO;
  const Eigen::AlignedBox3d box = worldBox(type.boxO(), out.X_WO);
  out.X_WO.translation() =
      Eigen::Vector3d(over_W.x() - box.center().x(), over_W.y() - box.center().y(),
                      over_W.z() + d.lift - box.min().z());
  return out;
}

double tiltFromVertical(const PlacedObject& o, const Eigen::Vector3d& up_O) {
  return std::acos(std::clamp((o.X_WO.linear() * up_O).z(), -1.0, 1.0));
}

// The furniture among `touching`, joined by "+"; empty when there is none or the floor is there.
std::string restingOn(const std::vector<std::string>& touching, const std::vector<Top>& tops) {
  if (std::find(touching.begin(), touching.end(), "floor") != touching.end()) return "";
  std::string on;
  for (const std::string& owner : touching)
    for (const Top& t : tops)
      if (t.name == owner) on += (on.empty() ? "" : "+") + owner;
  return on;
}

}  // namespace

Eigen::Vector3d upAxis(const PlacedObject& o) {
  const Eigen::Vector3d z_O = o.X_WO.linear().transpose() * Eigen::Vector3d::UnitZ();
  int axis = 0;
  z_O.cwiseAbs().maxCoeff(&axis);
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  up[axis] = z_O[axis] < 0 ? -1.0 : 1.0;
  return up;
}

DroppedObjects dropObjects(const Scenario& s, const Constellation& c, const StaticWorld& statics,
                           double share, std::mt19937_64& rng, int max_tries) {
  const int n = static_cast<int>(c.objects.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  shuffle(rng, order);
  DroppedObjects out;
  out.dropped.assign(order.begin(), order.begin() + evaluation::droppedCount(share, n));
  out.objects = c.objects;
  if (out.dropped.empty()) return out;

  std::vector<PlacedObject> standing;
  for (int i = 0; i < n; ++i)
    if (std::find(out.dropped.begin(), out.dropped.end(), i) == out.dropped.end())
      standing.push_back(c.objects[i]);
  DropWorld world(statics.shapes(), standing);
  std::vector<Top> tops;
  for (const Furniture& f : s.world.furniture)
    if (const auto b = world.boundsOf(f.name); !b.isEmpty()) tops.push_back({f.name, b});
  if (tops.empty()) {
    out.failure = "the world has no furniture to drop objects onto";
    out.objects.clear();
    return out;
  }

  out.note = "dropped:";
  for (const int i : out.dropped) {
    const PlacedObject& o = c.objects[i];
    const std::string owner = o.type + "/" + o.id;
    const ObjectType* type = s.findType(o.type);
    if (type == nullptr) throw std::invalid_argument("unknown object type '" + o.type + "'");
    const Eigen::Vector3d up_O = upAxis(o);
    const double height = std::abs(type->boxO().sizes().dot(up_O));
    std::optional<PlacedObject> rest;
    std::string on;
    for (int attempt = 0; attempt < max_tries && !rest; ++attempt) {
      const DropDraw d = drawDrop(tops, height, rng);
      if (world.enclosed(d.ray_from)) continue;  // inside mesh furniture, not above a top
      const auto hit = world.castDown(d.ray_from);
      if (!hit || hit->owner != tops[d.furniture].name) continue;
      if (hit->normal_W.z() < std::cos(kTopNormalRad)) continue;
      const PlacedObject start = startPose(o, *type, d, hit->point_W);
      if (!world.isFree(start)) continue;
      const Landing landing = world.drop(start);
      if (!landing.at_rest || tiltFromVertical(landing.object, up_O) > kUprightToleranceRad)
        continue;
      on = restingOn(landing.touching, tops);
      if (!on.empty()) rest = landing.object;
    }
    if (!rest) {
      out.failure = "no drop of " + owner + " in " + std::to_string(max_tries) +
                    " draws came to rest upright on furniture";
      out.objects.clear();
      return out;
    }
    world.stand(*rest);
    out.objects[i] = *rest;
    out.note += (out.note.size() > 8 ? ", " : " ") + owner + " on " + on;
  }
  return out;
}

}  // namespace asr::sim
