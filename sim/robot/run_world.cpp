#include "sim/robot/run_world.h"

#include <vector>

#include "sim/navigation/occupancy_rasterizer.h"

namespace asr::sim {
namespace {

FloorBand robotBand(const Scenario& s) { return FloorBand{0.02, s.robot.mount.ptu_position_R.z()}; }

}  // namespace

OccupancyGrid robotFloorMap(const Scenario& s, const CollisionWorld& world) {
  return rasterizeFloor(world, s.world.room_size.head<2>(),
                        s.simulation.navigation.grid_resolution_m, robotBand(s));
}

std::shared_ptr<const RunWorld> buildRunWorld(const Scenario& s, const Constellation& c,
                                              MeshLibrary& meshes) {
  auto world = std::make_shared<RunWorld>();
  world->collision = std::make_unique<const CollisionWorld>(s, c, meshes);
  world->floor = robotFloorMap(s, *world->collision);
  return world;
}

std::shared_ptr<const RunWorld> buildRunWorld(const StaticWorld& statics, const Scenario& s,
                                              const Constellation& c) {
  auto world = std::make_shared<RunWorld>();
  world->collision = std::make_unique<const CollisionWorld>(statics.shapes(), c);
  // Outside its reach an object changes no box test, so every other cell keeps the static state.
  std::vector<Eigen::AlignedBox3d> reach;
  for (int i = 0; i < world->collision->objectCount(); ++i)
    reach.push_back(world->collision->objectReach(i));
  world->floor = patchFloor(statics.floor(), *world->collision, s.world.room_size.head<2>(),
                            s.simulation.navigation.grid_resolution_m, robotBand(s), reach);
  return world;
}

}  // namespace asr::sim
