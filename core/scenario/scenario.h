#pragma once
// The scenario: everything a run needs, as plain data (metres, radians, seconds inside).
// Filled by sim/io/scenario_loader from YAML (where angles are degrees); documented field by
// field in docs/scenario-format.md. Immutable once loaded (model/state split, docs/architecture.md).

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/frustum.h"
#include "core/geometry/pose.h"
#include "core/geometry/stereo_frustum.h"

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

enum class FurnitureKind { Box, Table, Shelf, Mesh };

// One piece of furniture. X_WF places its frame: origin at the centre of its footprint on the
// floor, z up. `size` is its bounding box (x, y, z), metres.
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
  bool boundary_walls = true;        // walls along the room's four sides
  double wall_thickness = 0.1;
  std::vector<WallSegment> walls;    // extra walls inside the room
  std::vector<Furniture> furniture;
};

// ---- object types ---------------------------------------------------------------------------

struct ObjectType {
  std::string name;
  std::string mesh_path;                         // absolute path; empty: a box of `size`
  Rgba color;
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.1);  // bounding box in the object frame, m
  std::vector<Eigen::Vector3d> lines_of_sight;   // unit vectors in the object frame (Sec. VI-B)
  double detection_runtime_s = 3.0;              // recogniser runtime per search of this type
};

// ---- robot ----------------------------------------------------------------------------------

struct PanTiltUnit {
  double pan_min = -20.0 * M_PI / 180, pan_max = 20.0 * M_PI / 180;    // rad
  double tilt_min = -45.0 * M_PI / 180, tilt_max = 25.0 * M_PI / 180;  // rad
  double pan_speed = 50.0 * M_PI / 180, tilt_speed = 50.0 * M_PI / 180;  // rad/s
};

// Mount chain at pan = tilt = 0: base R -> pan/tilt axes (at `ptu_position_R`) -> camera pivot
// (at `pivot_offset_T` in the tilted frame) -> left/right camera at +-baseline/2 along y.
struct CameraMount {
  Eigen::Vector3d ptu_position_R = Eigen::Vector3d(0.0, 0.0, 1.425);  // pan/tilt axes in R, m
  Eigen::Vector3d pivot_offset_T = Eigen::Vector3d(0.0, 0.0, 0.06);   // camera pivot from axes, m
  double stereo_baseline = 0.153;                                     // m
};

struct Robot {
  double radius = 0.35;                 // footprint radius, m
  double wheel_base = 0.5;              // distance between the drive wheels, m
  double max_linear_speed = 0.5;        // m/s
  double max_angular_speed = 1.0;       // rad/s
  double max_linear_accel = 0.5;        // m/s^2
  double max_angular_accel = 1.5;       // rad/s^2
  PanTiltUnit ptu;
  CameraMount mount;
  FrustumParams frustum;                // per camera; paper: 30 x 20 deg, 0.4 .. 1.5 m
};

// ---- scenes (demonstrations) ----------------------------------------------------------------

// The recorded 6-DoF trajectory of one object in a demonstration: one pose per time step.
struct ObjectTrajectory {
  std::string type;
  std::string id;
  std::vector<Pose3> X_WO;  // per time step
};

// A scene model's demonstration, either given in the file (trajectories) or read from an
// original ASR sqlite recording (`recording_path`, imported by sim/io/ism_sqlite.h).
struct SceneDemonstration {
  std::string name;
  std::vector<ObjectTrajectory> trajectories;  // all of equal length
  std::string recording_path;                  // absolute; empty when trajectories are given
  std::string recording_pattern;               // pattern name inside the recording
};

// ---- constellations -------------------------------------------------------------------------

struct PlacedObject {
  std::string type;
  std::string id;
  Pose3 X_WO = Pose3::Identity();
};

struct RobotStart {
  double x = 0.0, y = 0.0, heading = 0.0;  // m, m, rad
  double pan = 0.0, tilt = 0.0;            // rad
};

struct Constellation {
  int number = 1;
  std::string description;
  RobotStart robot_start;
  std::vector<PlacedObject> objects;
};

// ---- simulation (docs/simulator.md) ---------------------------------------------------------

struct NavigationParams {
  double grid_resolution_m = 0.05;        // cell edge of the rasterised floor map, m
  double clearance_m = 0.10;              // preferred extra distance to obstacles when planning, m
  double goal_tolerance_m = 0.05;         // the base stops this close to the goal position, m
  double goal_tolerance_rad = 3.0 * M_PI / 180;  // and this close to the goal heading, rad
  double position_noise_m = 0.03;         // std. dev. of the final position per axis, m
  double heading_noise_rad = 2.0 * M_PI / 180;   // std. dev. of the final heading, rad
  double max_drive_time_s = 300;          // a move that takes longer is aborted, simulated s
  int max_planner_expansions = 1000000;   // A* gives up after expanding this many cells
};

struct DetectionSimParams {
  StereoMode frustum_mode = StereoMode::Both;  // which cameras must see an object
  double startup_s = 2.0;                 // fixed cost of one detection request, s
  double favourable_angle_rad = 63.43 * M_PI / 180;  // max angle to a line of sight, rad
  int occlusion_points = 9;               // points of an object tested by rays per camera
  double min_visible_fraction = 0.5;      // share of those points that must be unoccluded
  double position_noise_m = 0.0;          // std. dev. of the detected position per axis, m
  double orientation_noise_rad = 0.0;     // std. dev. of the detected rotation per axis, rad
  double false_negative_rate = 0.0;       // chance a visible object is missed, per request
  double false_positive_rate = 0.0;       // chance of a wrong detection, per searched type
};

struct LaserParams {
  double height_m = 0.3;                  // scan plane above the floor, m
  double fov_rad = 270.0 * M_PI / 180;    // full opening angle, centred on the heading, rad
  int beams = 541;
  double max_range_m = 10.0;              // m
};

struct SimulationParams {
  double time_step_s = 0.05;              // fixed integration step of the base, s
  NavigationParams navigation;
  DetectionSimParams detection;
  LaserParams laser;
};

// ---- parameters -----------------------------------------------------------------------------

struct RecognitionParams {
  double sensitivity = 0.1;                        // voxel edge length, m
  double max_orientation_deviation = M_PI / 6;     // rad (original: 30 deg)
  std::string rater = "simple";                    // "simple" | "apo"
};

struct NbvParams {
  int sphere_samples = 384;
  double hex_radius = 0.15;                        // m, coarse hexagon grid radius R
  double epsilon = 0.01;                           // rating change that stops the iteration
  int max_iterations = 20;
  double normal_angle_threshold = M_PI / 4;        // rad, rating of lines of sight
  double update_angle_threshold = M_PI / 4;        // rad, updateSet deactivation
  double omega_utility = 60, omega_pan = 1, omega_tilt = 1, omega_rotation = 10,
         omega_base = 135, omega_recognition = 10;
  double sigma_base = 2.0;                         // m, Gaussian of the base distance term
  double clearance = 0.1;                          // m, views keep this beyond the robot radius
};

struct StateMachineParams {
  double min_utility_for_moving = 0.1;
  double too_many_deactivated_ratio = 0.8;
  double required_scene_confidence = 0.85;
  int max_views = 50;
  double time_limit_s = 3600;                      // simulated seconds
  // The ASR loop's remaining settings (docs/asr-loop.md; docs/original-system.md, section 3).
  bool filter_viewports = true;                    // skip types searched at a stored view nearby
  double viewport_distance = 0.225;                // m, stored views closer than this ...
  double viewport_angle = 15.0 * M_PI / 180;       // rad, ... and turned less than this are equal
  int remaining_attempts = 1;                      // views retiring no line before a cloud is dropped
  std::string instance_selection = "greedy";       // "greedy" (paper) | "resampling" (original)
  int importance_resampled_size = 20;              // resampling: instances drawn per cloud
  double prediction_generation_factor = 1.0;       // scales the poses predicted per object
  bool aim_views = true;                           // turn each NBV to the centre of its poses
};

struct RenderParams {
  int width = 1280, height = 720;                  // pixels
  std::optional<Eigen::Vector3d> overview_eye;     // world, m; default: derived from the room
  std::optional<Eigen::Vector3d> overview_target;
  double overview_fovy = 50.0 * M_PI / 180;        // rad
  int camera_width = 640;                          // pixels, step camera images (height: fov)
  // Step overviews: "step" looks along overview_eye -> overview_target from as close as fits
  // the step's robot, views and predictions; "room" uses overview_eye/target as they are.
  std::string overview_framing = "step";
};

struct Parameters {
  RecognitionParams recognition;
  NbvParams nbv;
  StateMachineParams state_machine;
  RenderParams render;
  unsigned long long seed = 1;
};

// Where a key of the YAML file was (1-based), so checks after loading can still point at it.
struct SourceLocation {
  int line = 0;
  int column = 0;
};

struct Scenario {
  std::string name;        // from the file (`name:`) or the file's stem
  std::string source_path; // the YAML file it was read from
  World world;
  std::vector<ObjectType> object_types;
  Robot robot;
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
