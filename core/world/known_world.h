#pragma once
// What a search may know of the world before it looks (docs/strategies.md): the room with its
// walls and furniture, the object types, the robot's hardware and the scenes' demonstrations.
// Not where the objects of the constellation stand: that is the episode's ground truth, which
// lives with the scenario (core/scenario) and never reaches a strategy. A view of the
// scenario's data: the scenario must outlive it.

#include <vector>

#include "core/robot/robot_description.h"
#include "core/world/demonstration.h"
#include "core/world/world.h"

namespace asr {

struct KnownWorld {
  const World& world;
  const std::vector<ObjectType>& object_types;
  const Robot& robot;
  const std::vector<SceneDemonstration>& scenes;
};

}  // namespace asr
