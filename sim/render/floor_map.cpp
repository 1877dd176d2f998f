#include "sim/render/floor_map.h"

#include "sim/navigation/occupancy_rasterizer.h"
#include "sim/physics/collision_world.h"

namespace asr::sim {

OccupancyGrid robotFloorMap(const Scenario& s, const Constellation& c, MeshLibrary& meshes) {
  const CollisionWorld world(s, c, meshes);
  return rasterizeFloor(world, s.world.room_size.head<2>(),
                        s.simulation.navigation.grid_resolution_m,
                        FloorBand{0.02, s.robot.mount.ptu_position_R.z()});
}

}  // namespace asr::sim
