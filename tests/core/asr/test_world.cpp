#include "tests/core/asr/test_world.h"

#include <cmath>

#include "core/geometry/angles.h"
#include "core/ism/scene_demonstration.h"
#include "core/ism/tree_builder.h"

namespace asr::testing {
namespace {

ObjectType boxType(const std::string& name) {
  ObjectType t;
  t.name = name;
  t.size = {0.12, 0.12, 0.1};
  // A fan of lines towards the object's -y side (the robot's side of the table) and up.
  for (double yaw : {-135.0, -112.5, -90.0, -67.5, -45.0})
    for (double up : {10.0, 40.0}) {
      const double a = degToRad(yaw), e = degToRad(up);
      t.lines_of_sight.emplace_back(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a),
                                    std::sin(e));
    }
  return t;
}

// The box slid around (x, y) on a 4 x 4 grid of 10 cm, starting `phase` steps into it.
ObjectTrajectory slide(const std::string& type, double x, double y, int phase) {
  // Built whole: assigning "1" to the id afterwards trips GCC 12's false -Wrestrict on the
  // inlined string copy.
  ObjectTrajectory tr{.type = type, .id = "1", .X_WO = {}};
  for (int i = 0; i < 16; ++i) {
    const int k = (i + phase) % 16, row = k / 4, col = row % 2 ? 3 - k % 4 : k % 4;
    tr.X_WO.push_back(makePlanarPose(x - 0.05 + col * 0.1 / 3, y - 0.05 + row * 0.1 / 3, 0, 0.75));
  }
  return tr;
}

Furniture tableAt(const std::string& name, double x, double y, const Eigen::Vector3d& size) {
  Furniture table;
  table.name = name;
  table.kind = FurnitureKind::Table;
  table.X_WF = makePlanarPose(x, y, 0);
  table.size = size;
  return table;
}

}  // namespace

Scenario tableScenario() {
  Scenario s;
  s.name = "table";
  s.world.room_size = {6, 5, 2.6};
  s.world.furniture.push_back(tableAt("table", 3.0, 3.0, {2.2, 0.8, 0.75}));
  for (const char* n : {"a", "b", "c"}) s.object_types.push_back(boxType(n));
  s.robot.radius = 0.33;
  s.robot.mount.ptu_position_R = {0, 0, 1.45};
  s.robot.mount.pivot_offset_T = {0, 0, 0.04};

  SceneDemonstration demo;
  demo.name = "breakfast";
  demo.trajectories = {slide("a", 2.2, 2.95, 0), slide("b", 2.8, 3.05, 5),
                       slide("c", 3.8, 2.9, 10)};
  s.scenes.push_back(demo);

  Constellation c;
  c.number = 1;
  c.robot_start = {2.2, 1.95, degToRad(90), 0, degToRad(-35)};
  for (const auto& t : demo.trajectories) c.objects.push_back({t.type, t.id, t.X_WO.front()});
  s.constellations.push_back(c);

  s.parameters.recognition.sensitivity = 0.3;
  s.parameters.recognition.max_angle_deviation = degToRad(45);
  return s;
}

Scenario tableScenarioWithAbsentLunch() {
  Scenario s = tableScenario();
  s.world.furniture.push_back(tableAt("side_table", 5.0, 1.0, {0.5, 0.5, 0.75}));
  for (const char* n : {"d", "e"}) s.object_types.push_back(boxType(n));
  SceneDemonstration lunch;
  lunch.name = "lunch";
  lunch.trajectories = {slide("d", 4.9, 0.95, 0), slide("e", 5.1, 1.05, 5)};
  s.scenes.push_back(lunch);
  return s;
}

ism::SceneModelSet learnModels(const Scenario& scenario) {
  ism::SceneModelSet models;
  std::vector<ism::Demonstration> demos;
  for (const auto& d : scenario.scenes) demos.push_back(ism::demonstrationFromScenario(d, models));
  for (const auto& d : demos) ism::addSceneModel(models, ism::learnSceneModel(d));
  models.demonstrations = std::move(demos);  // as sim::learnScenarioSceneModels keeps them
  return models;
}

}  // namespace asr::testing
