#pragma once
// The scenario: everything a run needs, as plain data (metres, radians, seconds inside).
// Filled by sim/io/scenario/scenario_loader from YAML (where angles are degrees); documented field
// by field in docs/scenario-format.md. Immutable once loaded (model/state split,
// docs/architecture.md).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/asr/asr_parameters.h"
#include "core/asr/state_machine_parameters.h"
#include "core/common/parameter_check.h"
#include "core/geometry/pose.h"
#include "core/ism/recognition_parameters.h"
#include "core/nbv/nbv_parameters.h"
#include "core/robot/robot_description.h"
#include "core/scenario/simulation_parameters.h"
#include "core/world/demonstration.h"
#include "core/world/known_world.h"
#include "core/world/world.h"

namespace asr {

// ---- constellations -------------------------------------------------------------------------

struct PlacedObject {
  std::string type;
  std::string id;
  Pose3 X_WO = Pose3::Identity();
};

struct Constellation {
  int number = 1;
  std::string description;
  RobotStart robot_start;
  std::vector<PlacedObject> objects;
  // The scenes this constellation holds (`present:`, names of Scenario::scenes in the file's
  // order): the ground truth of which scenes a search should call present. The loader fills
  // every scene of the scenario when the key is absent, the paper's assumption.
  std::vector<std::string> present_scenes;
};

// ---- parameters -----------------------------------------------------------------------------
// Each component's parameters are its own struct, owned by its module, with one validate() that
// the loader runs (so `asr validate` checks all that `asr run` would): recognition (core/ism),
// NBV (core/nbv), state machine (core/asr), simulation (core/scenario/simulation_parameters.h).

// How a step overview is framed.
enum class OverviewFraming {
  Step,  // along overview_eye -> overview_target, as close as fits the step's robot, views, poses
  Room,  // overview_eye / overview_target as they are
};

const char* toString(OverviewFraming framing);  // "step" | "room"
// Inverse of toString; throws std::invalid_argument listing the accepted names.
OverviewFraming parseOverviewFraming(const std::string& name);

struct RenderParams {
  int width = 1280, height = 720;               // pixels
  std::optional<Eigen::Vector3d> overview_eye;  // world, m; default: derived from the room
  std::optional<Eigen::Vector3d> overview_target;
  double overview_fovy = 50.0 * M_PI / 180;  // rad
  int camera_width = 640;                    // pixels, step camera images (height: fov)
  OverviewFraming overview_framing = OverviewFraming::Step;  // of the step overviews

  // Every bad field under its key in the `render:` section; empty when valid.
  ParameterErrors validate() const;
};

struct Parameters {
  ism::RecognitionParams recognition;
  nbv::NbvSettings nbv;  // with the robot's hardware at run time: nbv::NbvParameters
  StateMachineParameters state_machine;
  RenderParams render;
  unsigned long long seed = 1;
};

// Where a key of the YAML file was (1-based), so checks after loading can still point at it.
struct SourceLocation {
  int line = 0;
  int column = 0;
};

struct Scenario {
  std::string name;         // from the file (`name:`) or the file's stem
  std::string source_path;  // the YAML file it was read from
  World world;
  std::vector<ObjectType> object_types;
  Robot robot;  // the hardware: base, pan-tilt unit, camera mount and cameras
  std::vector<SceneDemonstration> scenes;
  std::vector<Constellation> constellations;
  Parameters parameters;
  SimulationParams simulation;  // the `simulation:` section
  // Key path (e.g. "constellations[0].robot_start") -> location of its value in source_path.
  std::map<std::string, SourceLocation> source_map;

  const ObjectType* findType(const std::string& name) const;
  const Constellation* findConstellation(int number) const;
  // What a search may know of this scenario: everything but the constellations.
  KnownWorld known() const { return {world, object_types, robot, scenes}; }
};

// The scenario's state-machine, recognition and NBV parameters, the NBV's with its robot.
// Throws std::invalid_argument listing every invalid field.
AsrParameters asrParametersOf(const Scenario& scenario);

}  // namespace asr
