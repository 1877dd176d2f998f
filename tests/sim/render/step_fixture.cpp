#include "tests/sim/render/step_fixture.h"

#include <map>
#include <tuple>

#include "sim/navigation/occupancy_rasterizer.h"
#include "sim/physics/collision_world.h"
#include "sim/scenario_checks.h"
#include "tests/support/sample_steps.h"

namespace asr::sim::testing {

StepFixture& stepFixture(const std::string& name, int number, int width, int height,
                         int camera_width, int max_steps) {
  using Key = std::tuple<std::string, int, int, int, int, int>;
  static std::map<Key, std::unique_ptr<StepFixture>> cache;
  const Key key{name, number, width, height, camera_width, max_steps};
  if (auto it = cache.find(key); it != cache.end()) return *it->second;

  auto f = std::make_unique<StepFixture>();
  f->scenario =
      loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/" + name + ".yaml", f->meshes);
  f->scenario.parameters.render.width = width;
  f->scenario.parameters.render.height = height;
  f->scenario.parameters.render.camera_width = camera_width;
  f->constellation = f->scenario.findConstellation(number);
  const CollisionWorld world(f->scenario, *f->constellation, f->meshes);
  f->map = rasterizeFloor(world, f->scenario.world.room_size.head<2>(),
                          f->scenario.simulation.navigation.grid_resolution_m,
                          FloorBand{0.02, f->scenario.robot.mount.ptu_position_R.z()});
  SampleSearchSpec spec;
  spec.max_steps = max_steps;
  f->steps = sampleSearch(f->scenario, *f->constellation, f->map, spec, 7);
  return *(cache[key] = std::move(f));
}

}  // namespace asr::sim::testing
