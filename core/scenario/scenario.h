#pragma once
// The scenario: everything a run needs, as plain data (metres, radians, seconds inside).
// Filled by sim/io/scenario_loader from YAML (where angles are degrees); documented field by
// field in docs/scenario-format.md. Immutable once loaded (model/state split,
// docs/architecture.md).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/asr/state_machine_parameters.h"
#include "core/common/parameter_check.h"
#include "core/geometry/pose.h"
#include "core/ism/recognition_parameters.h"
#include "core/nbv/nbv_parameters.h"
#include "core/robot/robot_description.h"
#include "core/scenario/demonstration.h"
#include "core/scenario/simulation_parameters.h"

namespace asr {

struct Rgba {
  float r = 0.7f, g = 0.7f, b = 0.7f, a = 1.0f;  // linear, each in [0, 1]
};

// ---- world ----------------------------------------------------------------------------------

// An extra wall segment on the floor plan, from `from` to `to` (metres, world xy).
struct WallSegment {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double thickness = 0.1;
  double height = 2.5;
};

// Rack: an open frame of thin bars (a dish rack) holding objects above the surface it stands on;
// it supports nothing itself.
enum class FurnitureKind { Box, Table, Shelf, Rack, Mesh };

// One piece of furniture. X_WF places its frame: origin at the centre of its footprint on the
// floor (a rack's: on the surface it stands on), z up. `size` is its bounding box (x, y, z),
// metres.
struct Furniture {
  std::string name;
  FurnitureKind kind = FurnitureKind::Box;
  Pose3 X_WF = Pose3::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::vector<double> shelf_levels;  // Shelf only: board heights above the floor, metres
  std::string mesh_path;             // Mesh only: absolute path, resolved against the file
  Rgba color;
};

struct World {
  Eigen::Vector3d room_size = Eigen::Vector3d(10, 10, 2.5);  // room spans [0, x] x [0, y] x [0, z]
  bool boundary_walls = true;                                // walls along the room's four sides
  double wall_thickness = 0.1;
  std::vector<WallSegment> walls;  // extra walls inside the room
  std::vector<Furniture> furniture;
  // Objects may overlap each other (not furniture or walls) in the geometry checks: recorded
  // objects' bounding boxes overlap where the real shapes do not (docs/recordings.md).
  bool objects_may_overlap = false;
};

// ---- object types ---------------------------------------------------------------------------

struct ObjectType {
  std::string name;
  std::string mesh_path;  // absolute path; empty: a box of `size` or `box`
  Rgba color;
  // Extents of the bounding box in the object frame, m. Without `box`, the box stands on the
  // origin (origin at the centre of its bottom face); with `box`, these are box->sizes().
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.1);
  // The bounding box given by its corners in the object frame, m: for objects whose origin is
  // not at their base (the original's objects have it inside them, docs/recordings.md).
  std::optional<Eigen::AlignedBox3d> box;
  std::vector<Eigen::Vector3d> lines_of_sight;  // unit vectors in the object frame (Sec. VI-B)
  double detection_runtime_s = 3.0;             // recogniser runtime per search of this type

  // The bounding box in the object frame: `box`, or `size` standing on the origin.
  Eigen::AlignedBox3d boxO() const;
};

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
};

}  // namespace asr
