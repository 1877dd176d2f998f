#pragma once
// Inside sim/physics only: what WorldShapes holds, in Bullet's types, for CollisionWorld to
// reference. Nothing here changes after WorldShapes' constructor.

#include <btBulletCollisionCommon.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/physics/world_shapes.h"

namespace asr::sim {

struct BulletShapes {
  // The triangle data the mesh shapes point into; declared first so it outlives them.
  std::vector<std::vector<float>> vertex_storage;
  std::vector<std::vector<int>> index_storage;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> triangle_arrays;

  struct StaticBody {
    std::string owner;  // "floor", a wall or furniture name
    btTransform X_WS;   // the shape in the world
    std::unique_ptr<btCollisionShape> shape;
  };
  // In the order every CollisionWorld adds them: floor, wall and furniture parts, mesh furniture.
  std::vector<StaticBody> statics;

  struct TypeShape {
    std::unique_ptr<btCollisionShape> shape;
    // m, the shape's origin in the object frame (a box type: its box's centre)
    Eigen::Vector3d centre_O = Eigen::Vector3d::Zero();
  };
  std::map<std::string, TypeShape> types;  // by type name
};

}  // namespace asr::sim
