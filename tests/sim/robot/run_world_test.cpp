// A run world built from the scenario's StaticWorld is the world built from scratch: the same
// floor map cell for cell and the same answers of the collision world, in the shipped scenarios,
// with objects moved a little, over a table edge or on the floor, and on several threads at once.

#include "sim/robot/run_world.h"

#include <gtest/gtest.h>

#include <thread>

#include "core/geometry/angles.h"
#include "sim/io/scenario/scenario_loader.h"
#include "tests/sim/physics/same_answers.h"

namespace asr::sim {
namespace {

Scenario shipped(const std::string& name) {
  return loadScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

int differingCells(const OccupancyGrid& a, const OccupancyGrid& b) {
  int n = 0;
  for (int iy = 0; iy < a.height(); ++iy)
    for (int ix = 0; ix < a.width(); ++ix) n += a.state(ix, iy) != b.state(ix, iy);
  return n;
}

// The constellation's world both ways; returns how many floor cells its objects occupy beyond
// the static map.
int expectSameWorld(const Scenario& s, const StaticWorld& statics, const Constellation& c,
                    MeshLibrary& meshes) {
  const auto scratch = buildRunWorld(s, c, meshes);
  const auto shared = buildRunWorld(statics, s, c);
  EXPECT_TRUE(shared->floor == scratch->floor)
      << differingCells(shared->floor, scratch->floor) << " cells differ";
  testing::expectSameAnswers(*shared->collision, *scratch->collision, s.world.room_size, c);
  return differingCells(statics.floor(), scratch->floor);
}

// One object of `c`, moved by (dx, dy) and turned by dyaw about z.
Constellation moved(Constellation c, std::size_t index, double dx, double dy, double dyaw) {
  Pose3& X_WO = c.objects.at(index).X_WO;
  X_WO.pretranslate(Eigen::Vector3d(dx, dy, 0));
  X_WO.rotate(Eigen::AngleAxisd(dyaw, Eigen::Vector3d::UnitZ()));
  return c;
}

TEST(RunWorld, FromTheStaticWorldIsTheWorldBuiltFromScratchInEveryShippedConstellation) {
  for (const char* name : {"C1", "C2"}) {
    MeshLibrary meshes;
    const Scenario s = shipped(name);
    const StaticWorld statics(s, meshes);
    for (const Constellation& c : s.constellations) {
      SCOPED_TRACE(std::string(name) + " constellation " + std::to_string(c.number));
      expectSameWorld(s, statics, c, meshes);
    }
  }
}

TEST(RunWorld, FromTheStaticWorldWithAnObjectMovedAFewCentimetresAndTurned) {
  MeshLibrary meshes;
  const Scenario s = shipped("C2");
  const StaticWorld statics(s, meshes);
  const Constellation& c3 = *s.findConstellation(3);
  ASSERT_EQ(c3.objects[0].type, "cup");
  expectSameWorld(s, statics, moved(c3, 0, 0.03, -0.02, degToRad(7)), meshes);
  expectSameWorld(s, statics, moved(c3, 1, -0.04, 0.05, degToRad(-12)), meshes);
}

TEST(RunWorld, FromTheStaticWorldWithAnObjectOverTheTableEdge) {
  MeshLibrary meshes;
  const Scenario s = shipped("C2");
  const StaticWorld statics(s, meshes);
  // The plate (0.24 m across) half over table_a's east edge (x = 3.1): the table top no longer
  // covers every cell it occupies.
  Constellation c = *s.findConstellation(3);
  ASSERT_EQ(c.objects[1].type, "plate");
  c.objects[1].X_WO = makePlanarPose(3.12, 1.8, degToRad(20), 0.75);
  EXPECT_GT(expectSameWorld(s, statics, c, meshes), 5);
}

TEST(RunWorld, FromTheStaticWorldWithObjectsOnTheFloor) {
  MeshLibrary meshes;
  const Scenario s = shipped("C1");
  const StaticWorld statics(s, meshes);
  Constellation c = s.constellations[0];
  c.objects[2].X_WO = makePlanarPose(1.5, 1.0, degToRad(30));  // the purple box in the open
  c.objects[3].X_WO = makePlanarPose(2.02, 2.58, 0.4);         // the big red one at a table leg
  EXPECT_GT(expectSameWorld(s, statics, c, meshes), 10);
}

TEST(RunWorld, TheStaticFloorMapIsThatOfAWorldWithoutObjects) {
  MeshLibrary meshes;
  const Scenario s = shipped("C2");
  const StaticWorld statics(s, meshes);
  EXPECT_TRUE(statics.floor() == buildRunWorld(s, Constellation{}, meshes)->floor);
  EXPECT_EQ(buildRunWorld(statics, s, Constellation{})->collision->objectCount(), 0);
}

TEST(RunWorld, ManyThreadsBuildFromOneStaticWorld) {
  MeshLibrary meshes;
  const Scenario s = shipped("C2");
  const StaticWorld statics(s, meshes);
  std::vector<OccupancyGrid> expected;
  for (const Constellation& c : s.constellations)
    expected.push_back(buildRunWorld(s, c, meshes)->floor);
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      const std::size_t n = s.constellations.size();
      for (int round = 0; round < 3; ++round)
        for (std::size_t i = 0; i < n; ++i) {
          const std::size_t k = (i + t) % n;  // the threads start on different constellations
          const auto world = buildRunWorld(statics, s, s.constellations[k]);
          wrong[t] += !(world->floor == expected[k]) ||
                      world->collision->objectCount() != int(s.constellations[k].objects.size());
        }
    });
  for (auto& t : threads) t.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
}

TEST(RunWorld, RejectsAStaticWorldOfAnotherGrid) {
  MeshLibrary meshes;
  const Scenario s = shipped("C1");
  const StaticWorld statics(s, meshes);
  Scenario finer = s;
  finer.simulation.navigation.grid_resolution_m = 0.04;
  EXPECT_THROW(buildRunWorld(statics, finer, s.constellations[0]), std::invalid_argument);
  Constellation unknown = s.constellations[0];
  unknown.objects[0].type = "no_such_type";
  EXPECT_THROW(buildRunWorld(statics, s, unknown), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
