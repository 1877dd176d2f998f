// The defaults of the `simulation:` section work for the shipped scenarios: every robot start
// is free, and the robot can leave it and come back.
#include <gtest/gtest.h>

#include "sim/io/scenario/scenario_loader.h"
#include "sim/robot/simulated_robot.h"

namespace asr::sim {
namespace {

TEST(SimulatedRobotOnShippedScenarios, EveryStartIsFreeAndTheRobotCanMoveAway) {
  MeshLibrary meshes;
  for (const char* name : {"C1", "C2"}) {
    const Scenario s = loadScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    for (const Constellation& c : s.constellations) {
      SCOPED_TRACE(std::string(name) + " constellation " + std::to_string(c.number));
      SimulatedRobot robot(s, c, meshes, s.parameters.seed);
      const RobotConfiguration start = robot.configuration();
      EXPECT_GE(robot.planner().clearanceAt({start.x, start.y}), s.robot.radius);
      RobotConfiguration away = start;
      away.x = s.world.room_size.x() / 2;
      away.y = 0.8;
      const MoveResult there = robot.moveTo(away);
      EXPECT_EQ(there.status, MoveStatus::Reached) << there.message;
      const MoveResult back = robot.moveTo(start);
      EXPECT_EQ(back.status, MoveStatus::Reached) << back.message;
    }
  }
}

}  // namespace
}  // namespace asr::sim
