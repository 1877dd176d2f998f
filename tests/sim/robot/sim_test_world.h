#pragma once
// Small worlds built in code for the simulator's tests: a 6 m x 4 m room with one table in the
// middle (x 2..4, y 1.6..2.4) and a box-shaped object standing on it.

#include "core/scenario/scenario.h"

namespace asr::sim::testing {

inline Scenario tableRoom() {
  Scenario s;
  s.world.room_size = Eigen::Vector3d(6, 4, 2.5);
  Furniture table;
  table.name = "table";
  table.kind = FurnitureKind::Table;
  table.X_WF = makePlanarPose(3, 2, 0);
  table.size = Eigen::Vector3d(2.0, 0.8, 0.75);
  s.world.furniture.push_back(table);
  ObjectType box;
  box.name = "box";
  box.size = Eigen::Vector3d(0.1, 0.1, 0.2);
  s.object_types.push_back(box);
  s.robot.radius = 0.3;
  return s;
}

// The robot south of the table, facing it (+y); the box near the table's south edge. The box
// type has no lines of sight, so it is seen from everywhere.
inline Constellation southOfTable() {
  Constellation c;
  c.robot_start = RobotStart{3.0, 0.8, M_PI / 2, 0.0, 0.0};
  c.objects.push_back({"box", "1", makePlanarPose(3.0, 1.8, 0.0, 0.75)});
  return c;
}

}  // namespace asr::sim::testing
