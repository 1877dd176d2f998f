#pragma once
// Internal to the scenario loader: the readers of the file's sections (one .cpp each) and the
// helpers they share. Every reader reports problems to the context's sink and returns what it
// could read; the loader throws if anything was reported.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/scenario/scenario.h"
#include "sim/io/yaml/yaml_reader.h"

namespace asr::sim::scenario_io {

struct Context {
  YamlReader& reader;
  std::filesystem::path base_dir;                      // directory of the scenario file, absolute
  std::optional<Eigen::Vector3d> room;                 // room size once read and valid
  std::optional<std::vector<std::string>> type_names;  // declared object types, once readable
  bool ptu_valid = true;  // the robot's PTU limits were read without error
  std::optional<std::vector<std::string>> scene_names;  // declared scene names, once readable
};

// ---- shared helpers (scenario_common.cpp) ----

// The keys a pose mapping may hold besides its own: position and the three orientation forms.
std::vector<std::string> withPoseKeys(std::vector<std::string> keys);

// One of yaw (deg about z), rpy [r, p, y] (deg, Rz(y) Ry(p) Rx(r)) or orientation [w, x, y, z]
// (unit within 1e-3); identity when none is given. Nothing if bad or given more than once.
std::optional<Eigen::Quaterniond> readOrientation(Context& ctx, MapReader& map);

// position ([x, y, z], or also [x, y] with z = 0 when `planar_allowed`) and orientation.
std::optional<Pose3> readPose(Context& ctx, MapReader& map, bool planar_allowed);

// [r, g, b] or [r, g, b, a], each in [0, 1].
std::optional<Rgba> readColor(Context& ctx, const YamlField& field);

// A path relative to the scenario file (or absolute), made absolute and normalised; reported
// with its resolved form when no such file exists. `what` names it ("mesh file").
std::optional<std::string> readExistingFile(Context& ctx, const YamlField& field,
                                            const std::string& what);

// Reports `point` (world, m) outside the room box at `field`; xy only when `check_z` is false.
void checkInsideRoom(Context& ctx, const YamlField& field, const Eigen::Vector3d& point,
                     bool check_z, const std::string& what);

// Reports a type that is not among the declared object types, with a did-you-mean.
void checkObjectType(Context& ctx, const YamlField& field, const std::string& type);

// Reports `key` seen before in this list as "duplicate <description> (first given on line N)";
// `seen` keeps the first occurrences with their 1-based lines.
void checkUnique(Context& ctx, const YamlField& field, const std::string& key,
                 const std::string& description, std::vector<std::pair<std::string, int>>& seen);

// The robot's own numbers (each > 0; the angular ones in degrees in the file), in the order that
// readRobot allows them and scenarioYaml (scenario_yaml_writer.cpp) writes them.
struct RobotNumber {
  const char* key;
  double Robot::*member;
  bool degrees;
};
extern const std::vector<RobotNumber> kRobotNumbers;

// ---- sections, one file each: scenario_world.cpp, scenario_object_types.cpp,
// scenario_robot.cpp, scenario_scenes.cpp, scenario_constellations.cpp, scenario_parameters.cpp
World readWorld(Context& ctx, const YamlField& field);
std::vector<ObjectType> readObjectTypes(Context& ctx, const YamlField& field);
Robot readRobot(Context& ctx, const YamlField& field);
// Needs ctx.room and ctx.type_names (read world and object types first); sets ctx.scene_names.
std::vector<SceneDemonstration> readScenes(Context& ctx, const YamlField& field);
// Needs ctx.scene_names for `present` (none: the scenario has no scenes).
std::vector<Constellation> readConstellations(Context& ctx, const YamlField& field,
                                              const Robot& robot);
Parameters readParameters(Context& ctx, const YamlField& field);
SimulationParams readSimulation(Context& ctx, const YamlField& field);  // scenario_simulation.cpp

}  // namespace asr::sim::scenario_io
