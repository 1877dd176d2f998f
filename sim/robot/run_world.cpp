#include "sim/robot/run_world.h"

#include "sim/navigation/occupancy_rasterizer.h"

namespace asr::sim {

OccupancyGrid robotFloorMap(const Scenario& s, const CollisionWorld& world) {
  return rasterizeFloor(world, s.world.room_size.head<2>(),
                        s.simulation.navigation.grid_resolution_m,
                        FloorBand{0.02, s.robot.mount.ptu_position_R.z()});
}

std::shared_ptr<const RunWorld> buildRunWorld(const Scenario& s, const Constellation& c,
                                              MeshLibrary& meshes) {
  auto world = std::make_shared<RunWorld>();
  world->collision = std::make_unique<const CollisionWorld>(s, c, meshes);
  world->floor = robotFloorMap(s, *world->collision);
  return world;
}

}  // namespace asr::sim
