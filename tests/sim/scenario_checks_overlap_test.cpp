// The geometry check of objects inside each other, and `world.objects_may_overlap`, which lets
// recorded objects' boxes overlap each other but never furniture.
#include <gtest/gtest.h>

#include "sim/io/scenario/scenario_loader.h"
#include "sim/scenario_checks.h"

namespace asr::sim {
namespace {

// Two 0.1 m cubes 5 cm into each other on a table; `extra` goes into the world section.
std::string scenario(const std::string& extra, double second_z = 0.75) {
  return "world:\n  room: {size: [4, 4, 2.5]}\n" + extra +
         "  furniture:\n    - {name: table, kind: table, position: [2, 2], size: [1, 0.6, 0.75]}\n"
         "object_types:\n  - {name: cube, size: [0.1, 0.1, 0.1]}\nrobot: {}\n"
         "constellations:\n  - number: 1\n    robot_start: {x: 0.6, y: 0.6}\n    objects:\n"
         "      - {type: cube, id: a, position: [2.0, 2.0, 0.75]}\n"
         "      - {type: cube, id: b, position: [2.05, 2.0, " +
         std::to_string(second_z) + "]}\n";
}

std::vector<Diagnostic> check(const std::string& text) {
  MeshLibrary meshes;
  return checkScenarioGeometry(loadScenarioFromString(text, "/tmp/overlap.yaml"), meshes);
}

TEST(ScenarioChecksOverlap, ObjectsInsideEachOtherAreRejectedByDefault) {
  const auto d = check(scenario(""));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NE(d[0].message.find("deep inside cube/"), std::string::npos) << d[0].message;
}

TEST(ScenarioChecksOverlap, ObjectsMayOverlapEachOtherButNotFurniture) {
  EXPECT_TRUE(check(scenario("  objects_may_overlap: true\n")).empty());
  const auto sunk = check(scenario("  objects_may_overlap: true\n", 0.70));
  ASSERT_EQ(sunk.size(), 1u);
  EXPECT_EQ(sunk[0].key_path, "constellations[0].objects[1]");
  EXPECT_NE(sunk[0].message.find("deep inside table"), std::string::npos) << sunk[0].message;
}

}  // namespace
}  // namespace asr::sim
