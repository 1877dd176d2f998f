#pragma once
// Objects dropped onto furniture with Bullet's rigid-body dynamics (docs/evaluation.md,
// "Families", drop). A dynamics world of a scenario's static bodies (floor, walls, furniture) and
// the objects standing in it; one object at a time falls into it from a pose under gravity, in
// fixed steps, until it comes to rest or a bound on the steps, and may then stand there for the
// objects dropped after it. Where the furniture's tops are is found from the same collision
// geometry (rays cast straight down), not from the support surfaces the searches use. The shapes
// are shared (WorldShapes), the world is not: one DropWorld serves one thread, and the same drops
// in the same order give the same rest poses. Bullet stays behind this interface.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/scenario/scenario.h"
#include "sim/physics/world_shapes.h"

namespace asr::sim {

constexpr double kDropStepS = 1.0 / 240.0;  // s, the fixed step of the simulation
constexpr int kMaxDropSteps = 720;          // 3 s for the fall and for settling
// At rest: slower than these in every one of kRestSteps consecutive steps.
constexpr double kRestSpeed = 0.005;        // m/s, of the centre of mass
constexpr double kRestAngularSpeed = 0.05;  // rad/s
constexpr int kRestSteps = 24;              // 0.1 s
constexpr double kTouchDistance = 0.002;    // m: bodies this close to the object touch it

// The first body a ray straight down meets.
struct DownHit {
  Eigen::Vector3d point_W;
  Eigen::Vector3d normal_W;  // the face's outward normal (a mesh's as its triangles wind)
  std::string owner;         // "floor", a wall or furniture name, or "type/id" of an object
};

struct Landing {
  bool at_rest = false;  // came to rest within kMaxDropSteps
  PlacedObject object;   // where it stopped: at rest, or where the step bound left it
  int steps = 0;
  // The bodies within kTouchDistance of it where it stopped, by owner, sorted and unique.
  std::vector<std::string> touching;
};

class DropWorld {
 public:
  // The static bodies of `shapes` and the `standing` objects (of types `shapes` has), fixed.
  // Throws std::invalid_argument for null shapes or an unknown object type.
  DropWorld(std::shared_ptr<const WorldShapes> shapes, const std::vector<PlacedObject>& standing);
  ~DropWorld();
  DropWorld(const DropWorld&) = delete;
  DropWorld& operator=(const DropWorld&) = delete;

  // The box around the static bodies `owner` (a furniture or wall name) consists of, in the
  // world; empty when it has none.
  Eigen::AlignedBox3d boundsOf(const std::string& owner) const;

  // The first body below `from_W` on a ray straight down to 1 cm under the floor.
  std::optional<DownHit> castDown(const Eigen::Vector3d& from_W) const;

  // Whether `p_W` lies inside a closed mesh (mesh furniture is hollow to Bullet, so no contact
  // test sees an object inside one): the first face a ray straight up from it meets is seen
  // from behind.
  bool enclosed(const Eigen::Vector3d& p_W) const;

  // Whether `object` overlaps no body by more than `tolerance` (m).
  bool isFree(const PlacedObject& object, double tolerance = 0.001) const;

  // `object` released without speed at its pose and simulated until it rests (docs/evaluation.md:
  // its mass at the centre of its shape's box, friction 0.6, no bounce). The world is as before
  // afterwards: the object is not left in it.
  Landing drop(const PlacedObject& object);

  // Fixes `object` where it is: later drops land on it and isFree sees it.
  void stand(const PlacedObject& object);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asr::sim
