#pragma once
// The Bullet shapes of a scenario that no constellation changes: the floor, the solid parts of
// walls and furniture, mesh furniture as triangle meshes, and one shape per object type (the
// convex hull of its mesh, or its box). Built once per scenario and immutable afterwards. Bullet's
// queries only read shapes, so the collision worlds of many constellations, on many threads at
// once, may reference one WorldShapes (each CollisionWorld keeps it alive). Bullet stays behind
// this interface.

#include <memory>
#include <string>

#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"

namespace asr::sim {

struct BulletShapes;  // the shapes in Bullet's types (sim/physics/bullet_shapes.h)

class WorldShapes {
 public:
  // The static bodies and every object type of `scenario`. Throws MeshLoadError when a mesh
  // cannot be loaded.
  WorldShapes(const Scenario& scenario, MeshLibrary& meshes);
  // The static bodies and only the types that `constellation` places, so that a world of one
  // constellation loads no other mesh. Throws std::invalid_argument for a type the scenario does
  // not define.
  WorldShapes(const Scenario& scenario, const Constellation& constellation, MeshLibrary& meshes);
  ~WorldShapes();
  WorldShapes(const WorldShapes&) = delete;
  WorldShapes& operator=(const WorldShapes&) = delete;

  // Floor, wall and furniture parts, mesh furniture.
  int staticBodyCount() const;
  bool hasType(const std::string& name) const;

  // For sim/physics (CollisionWorld): opaque everywhere else.
  const BulletShapes& bullet() const { return *bullet_; }

 private:
  std::unique_ptr<BulletShapes> bullet_;
};

}  // namespace asr::sim
