#include "sim/robot/static_world.h"

#include "sim/physics/collision_world.h"
#include "sim/robot/run_world.h"

namespace asr::sim {

StaticWorld::StaticWorld(const Scenario& scenario, MeshLibrary& meshes)
    : shapes_(std::make_shared<const WorldShapes>(scenario, meshes)) {
  // A world of the static bodies alone, only to rasterise them; dropped afterwards.
  const CollisionWorld statics(shapes_, Constellation{});
  floor_ = robotFloorMap(scenario, statics);
}

}  // namespace asr::sim
