#include "sim/render/floor_map.h"

#include "sim/physics/collision_world.h"
#include "sim/robot/run_world.h"

namespace asr::sim {

OccupancyGrid robotFloorMap(const Scenario& s, const Constellation& c, MeshLibrary& meshes) {
  const CollisionWorld world(s, c, meshes);
  return robotFloorMap(s, world);
}

}  // namespace asr::sim
