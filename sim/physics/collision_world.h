#pragma once
// The Bullet collision world of one constellation: floor, walls, furniture and the true objects
// (paper Sec. VII: the objects that are really in the world). Its bodies reference the shapes of
// a WorldShapes (sim/physics/world_shapes.h), which may be shared with the worlds of other
// constellations. Queries are const but not thread-safe (Bullet keeps per-world scratch state):
// one world serves one thread. Bullet stays behind this interface.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/physics/world_shapes.h"

namespace asr::sim {

struct RayHit {
  Eigen::Vector3d point_W;
  Eigen::Vector3d normal_W;
  double fraction = 1.0;  // along the ray, in [0, 1]
  std::string owner;      // furniture, wall or "type/id" of an object; "floor"
};

// A contact deeper than a tolerance between two bodies that should not overlap.
struct Penetration {
  std::string a, b;
  double depth = 0.0;  // m
};

class CollisionWorld {
 public:
  // Objects are convex hulls of their meshes (or boxes of their type's size, origin at the centre
  // of the bottom face); mesh furniture is a static triangle mesh. Builds shapes of its own
  // (WorldShapes(scenario, constellation, meshes)).
  CollisionWorld(const Scenario& scenario, const Constellation& constellation, MeshLibrary& meshes);
  // The static bodies of `shapes` and the objects of `constellation` (of the scenario `shapes`
  // was built from), with the same bodies in the same order and so the same answers as the
  // constructor above; keeps `shapes` alive. Throws std::invalid_argument for null shapes or
  // an object type `shapes` does not have.
  CollisionWorld(std::shared_ptr<const WorldShapes> shapes, const Constellation& constellation);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  int staticBodyCount() const;
  int objectCount() const;

  // The first hit along the segment from `from_W` to `to_W`, if any.
  std::optional<RayHit> castRay(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const;

  // The index of the object body named `owner` ("type/id"), or -1 when there is none.
  int objectIndex(const std::string& owner) const;
  // Whether the segment from `from_W` to `to_W` hits any body but the object `except_object`
  // (an objectIndex, or -1 for none) and the objects `also_except`. Cheaper than castRay: it
  // stops at the first hit found and never tests the excepted objects (occlusion tests,
  // sim/detection/object_detector.h).
  bool segmentBlocked(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                      int except_object = -1, const std::vector<int>& also_except = {}) const;

  // Whether a vertical cylinder of `radius` standing on the floor at (x, y) (from 2 cm above the
  // floor up to `height`) overlaps anything static or any object by more than `tolerance`.
  bool cylinderCollides(double x, double y, double radius, double height,
                        double tolerance = 0.005) const;

  // Whether the axis-aligned box [lo, hi] (world, m) overlaps anything static or any object by
  // more than `tolerance` (the floor map's cells, sim/navigation/occupancy_rasterizer.h).
  bool boxCollides(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                   double tolerance = 0.001) const;

  // The box outside which object `index` (in constellation order) cannot change the answer of any
  // box or cylinder test: the bounds Bullet's broadphase keeps for it (its AABB grown by Bullet's
  // contact and tree margins); a test whose bounds miss it never reaches the object. Throws
  // std::out_of_range for an index that is not an object's.
  Eigen::AlignedBox3d objectReach(int index) const;

  // Objects that overlap furniture, walls or (with `object_pairs`) each other by more than
  // `tolerance`: a scenario placing an object inside a table top is almost always a typo.
  std::vector<Penetration> objectPenetrations(double tolerance = 0.01,
                                              bool object_pairs = true) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asr::sim
