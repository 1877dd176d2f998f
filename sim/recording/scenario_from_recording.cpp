#include "sim/recording/scenario_from_recording.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "core/asr/state_machine_parameters.h"
#include "core/geometry/angles.h"
#include "core/ism/recognizer.h"
#include "core/ism/tree_builder.h"
#include "core/world/furniture_geometry.h"
#include "core/world/support_inference.h"
#include "sim/evaluation/start_pose.h"
#include "sim/io/ism/ism_sqlite.h"
#include "sim/io/scenario/object_types_file.h"
#include "sim/io/scenario/scenario_loader.h"
#include "sim/io/scenario/scenario_yaml_writer.h"
#include "sim/robot/run_world.h"
#include "sim/scenario_checks.h"

namespace asr::sim {
namespace {

// Free floor around everything: the robot (0.33 m) stands up to fcp (1.5 m) from what it looks
// at, and must pass around the furniture.
constexpr double kRoomMargin = 1.5;
constexpr double kMinRoomHeight = 2.6;
// A recording whose objects' up axes (-y, docs/recordings.md "Object frames") average more than
// this from +z is not in a z-up map frame: the map-frame recordings average within 8 deg of +z
// (story_1 7.7, Gedeck_Schrank_2 4.9), the gedeck recording aligned to marker_3 139.5 deg (its
// frame seems a camera's: y down, z forward, looking down about 50 deg).
constexpr double kMaxUpTilt = degToRad(45);
// A turned recording has no floor: its lowest base is put where story_1's gedeck scene (the same
// table setting) has its lowest base, on a table 0.699 m high (scenarios/kitchen.yaml).
constexpr double kReorientedBaseHeight = 0.70;
// Draws of drawStart (each a random object of the constellation and up to 2000 poses about it).
constexpr int kStartDraws = 20;

// The MILD as the shipped scenarios give it (scenarios/C1.yaml, C2.yaml; paper Sec. VII).
Robot mildRobot() {
  Robot r;
  r.radius = 0.33;
  r.wheel_base = 0.45;
  r.max_linear_speed = 0.5;
  r.max_angular_speed = degToRad(60);
  r.max_linear_accel = 0.5;
  r.max_angular_accel = degToRad(90);
  r.mount.ptu_position_R = Eigen::Vector3d(0, 0, 1.45);
  r.mount.pivot_offset_T = Eigen::Vector3d(0, 0, 0.04);
  return r;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The recording's patterns that `wanted` names (all when empty), in the recording's order.
std::vector<const ism::Demonstration*> chooseScenes(const std::vector<ism::Demonstration>& demos,
                                                    const std::vector<std::string>& wanted,
                                                    const std::string& path) {
  std::vector<std::string> available;
  for (const auto& d : demos) available.push_back(d.scene_name);
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    if (std::find(available.begin(), available.end(), wanted[i]) == available.end())
      throw FromRecordingError("ASR recording '" + path + "': no pattern '" + wanted[i] +
                               "' (available: " + join(available) + ")");
    if (std::find(wanted.begin(), wanted.begin() + i, wanted[i]) != wanted.begin() + i)
      throw FromRecordingError("--scenes: '" + wanted[i] + "' is given twice");
  }
  std::vector<const ism::Demonstration*> out;
  for (const auto& d : demos)
    if (wanted.empty() || std::find(wanted.begin(), wanted.end(), d.scene_name) != wanted.end())
      out.push_back(&d);
  return out;
}

// The objects of `demo` at set `set` (default the last), in track order.
std::vector<PlacedObject> objectsAtSet(const ism::Demonstration& demo, std::optional<int> set,
                                       const std::vector<std::string>& type_names,
                                       const std::vector<std::string>& instance_ids,
                                       const std::string& path, int& chosen) {
  const int sets = demo.tracks.empty() ? 0 : static_cast<int>(demo.tracks[0].poses.size());
  if (sets == 0)
    throw FromRecordingError("ASR recording '" + path + "': pattern '" + demo.scene_name +
                             "' has no recorded poses");
  chosen = set.value_or(sets - 1);
  if (chosen < 0 || chosen >= sets)
    throw FromRecordingError("--set " + std::to_string(chosen) + ": pattern '" + demo.scene_name +
                             "' of '" + path + "' has " + std::to_string(sets) + " sets (0 .. " +
                             std::to_string(sets - 1) + ")");
  std::vector<PlacedObject> out;
  for (const auto& track : demo.tracks) {
    const auto& pose = track.poses[chosen];
    if (pose) out.push_back({type_names[track.type], instance_ids[track.instance], *pose});
  }
  return out;
}

// The mean of the up axes (-y) of every recorded pose of the chosen patterns, normalised.
Eigen::Vector3d recordedUp(const std::vector<const ism::Demonstration*>& chosen) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const ism::Demonstration* d : chosen)
    for (const ism::Track& t : d->tracks)
      for (const auto& pose : t.poses)
        if (pose) sum -= pose->linear().col(1);
  return sum.norm() > 1e-9 ? Eigen::Vector3d(sum.normalized()) : Eigen::Vector3d::UnitZ();
}

// When the recording's up (recordedUp) is more than kMaxUpTilt from +z: turns every object of
// the constellations about the recording's origin by the smallest rotation that takes that up to
// +z, then lifts them all so that the lowest base (of the objects' boxes) is at
// kReorientedBaseHeight. Relative poses are kept. Says what it did in `warnings`.
void reorient(Scenario& s, const Eigen::Vector3d& up, std::vector<std::string>& warnings) {
  const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0));
  if (tilt <= kMaxUpTilt) return;
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ());
  double lowest = INFINITY;
  for (Constellation& c : s.constellations) {
    for (PlacedObject& o : c.objects) {
      o.X_WO = Pose3(turn) * o.X_WO;
      lowest = std::min(lowest, worldBox(s.findType(o.type)->boxO(), o.X_WO).min().z());
    }
  }
  const double lift = kReorientedBaseHeight - lowest;
  for (Constellation& c : s.constellations)
    for (PlacedObject& o : c.objects) o.X_WO.translation().z() += lift;
  char text[400];
  std::snprintf(text, sizeof text,
                "the recording is not in a z-up frame: its objects' up axes (-y) average %.1f deg "
                "from +z, along (%.3f, %.3f, %.3f); turned by that angle to make it +z, and "
                "lifted by %.3f m so that the lowest base is at %.2f m",
                radToDeg(tilt), up.x(), up.y(), up.z(), lift, kReorientedBaseHeight);
  warnings.push_back(text);
  for (Constellation& c : s.constellations)
    c.description += ", turned and lifted into a z-up frame (the recording's is not)";
}

// The scenes each constellation holds (its `present` key): its own pattern, and every other chosen
// pattern whose scene model (learnt as the scenario will learn it) recognises the constellation's
// objects completely at the default required confidence. Patterns recorded with the same objects
// in the same arrangement (story_1's gedeck and Gedeck_Ende) are then both held, as a run
// recognises both.
void markPresentScenes(std::vector<Constellation>& constellations,
                       const std::vector<const ism::Demonstration*>& chosen,
                       const std::vector<std::string>& type_names,
                       const std::vector<std::string>& instance_ids) {
  ism::SceneModelSet models{type_names, instance_ids, {}, {}};
  for (const ism::Demonstration* d : chosen) ism::addSceneModel(models, ism::learnSceneModel(*d));
  const ism::Recognizer recognizer(models, ism::RecognitionParams{});
  const double required = StateMachineParameters{}.required_scene_confidence;
  for (Constellation& c : constellations) {
    std::vector<ism::Observation> observed;
    for (const PlacedObject& o : c.objects)
      observed.push_back(
          {ism::findName(type_names, o.type), ism::findName(instance_ids, o.id), o.X_WO, 1.0});
    for (const ism::SceneInstance& r : recognizer.recognize(observed)) {
      const std::string& name = models.scenes[r.scene].scene_name;
      const bool held = std::find(c.present_scenes.begin(), c.present_scenes.end(), name) !=
                        c.present_scenes.end();
      if (!held && r.missing.empty() && r.confidence >= required) c.present_scenes.push_back(name);
    }
    std::vector<std::string> ordered;  // in the scenario's scene order
    for (const ism::Demonstration* d : chosen)
      if (std::find(c.present_scenes.begin(), c.present_scenes.end(), d->scene_name) !=
          c.present_scenes.end())
        ordered.push_back(d->scene_name);
    c.present_scenes = ordered;
  }
}

// The types the scenes use, from the file or, missing there, a default box (warned).
std::vector<ObjectType> typesFor(const std::vector<Constellation>& constellations,
                                 const std::vector<ObjectType>& from_file,
                                 const std::string& types_path,
                                 std::vector<std::string>& warnings) {
  std::vector<ObjectType> out;
  for (const Constellation& c : constellations) {
    for (const PlacedObject& o : c.objects) {
      if (std::any_of(out.begin(), out.end(),
                      [&](const ObjectType& t) { return t.name == o.type; }))
        continue;
      const auto it = std::find_if(from_file.begin(), from_file.end(),
                                   [&](const ObjectType& t) { return t.name == o.type; });
      if (it != from_file.end()) {
        out.push_back(*it);
        continue;
      }
      ObjectType t;
      t.name = o.type;
      const Eigen::Vector3d half = Eigen::Vector3d::Constant(kDefaultBoxHalfEdge);
      t.box = Eigen::AlignedBox3d(-half, half);
      t.size = t.box->sizes();
      warnings.push_back("types file '" + types_path + "' has no type '" + o.type +
                         "': using a 0.1 m box centred on its origin, seen from everywhere");
      out.push_back(t);
    }
  }
  return out;
}

// The margin of free floor on each side of the room's content (-x, +x, -y, +y): kRoomMargin,
// but none behind a shelf that is the outermost thing on that side: a cupboard stands against
// a wall, and the robot cannot look into it from behind (the NBV does not model its panels).
std::array<double, 4> roomMargins(const std::vector<Furniture>& furniture,
                                  const Eigen::AlignedBox3d& all) {
  std::array<double, 4> margin;
  margin.fill(kRoomMargin);
  const Eigen::Vector2d normals[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (const Furniture& f : furniture) {
    if (f.kind != FurnitureKind::Shelf) continue;
    const Eigen::Vector2d back = -(f.X_WF.linear() * Eigen::Vector3d::UnitX()).head<2>();
    Eigen::AlignedBox3d reach;
    for (const auto& part : furnitureParts(f)) {
      const Eigen::Vector3d half = part.box.size / 2;
      reach.extend(worldBox(Eigen::AlignedBox3d(-half, half), part.box.X_WB));
    }
    for (int side = 0; side < 4; ++side) {
      if (back.dot(normals[side]) < 0.99) continue;
      const int axis = side / 2;
      const double outer = side % 2 ? reach.max()[axis] : reach.min()[axis];
      const double extreme = side % 2 ? all.max()[axis] : all.min()[axis];
      if (std::abs(outer - extreme) < 1e-6) margin[side] = 0.0;
    }
  }
  return margin;
}

// The furniture under the objects and the room around everything; moves furniture and objects
// by the same xy shift so that the room spans [0, x] x [0, y]. Returns a point in the free
// margin, in a corner whose two sides have one (drawn starts must connect to it).
Eigen::Vector2d inferWorld(Scenario& s) {
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const Constellation& c : s.constellations)
    for (const PlacedObject& o : c.objects)
      boxes.push_back(worldBox(s.findType(o.type)->boxO(), o.X_WO));
  s.world.furniture = inferSupports(boxes);
  Eigen::AlignedBox3d all;
  for (const auto& b : boxes) all.extend(b);
  for (const Furniture& f : s.world.furniture) {
    for (const auto& part : furnitureParts(f)) {
      const Eigen::Vector3d half = part.box.size / 2;
      all.extend(worldBox(Eigen::AlignedBox3d(-half, half), part.box.X_WB));
    }
  }
  const std::array<double, 4> margin = roomMargins(s.world.furniture, all);
  // Shifted by whole centimetres, so the file's numbers stay readable.
  Eigen::Vector2d shift = Eigen::Vector2d(margin[0], margin[2]) - all.min().head<2>();
  shift = (shift * 100).array().ceil() / 100;
  const Eigen::Vector3d shift3(shift.x(), shift.y(), 0);
  for (Furniture& f : s.world.furniture) f.X_WF.translation() += shift3;
  for (Constellation& c : s.constellations)
    for (PlacedObject& o : c.objects) o.X_WO.translation() += shift3;
  const Eigen::Vector2d extent =
      all.max().head<2>() + shift + Eigen::Vector2d(margin[1], margin[3]);
  s.world.room_size =
      Eigen::Vector3d(std::ceil(extent.x() * 100) / 100, std::ceil(extent.y() * 100) / 100,
                      std::max(kMinRoomHeight, std::ceil((all.max().z() + 0.3) * 10) / 10));
  const double in = kRoomMargin / 2;
  return Eigen::Vector2d(margin[0] > 0 ? in : s.world.room_size.x() - in,
                         margin[2] > 0 ? in : s.world.room_size.y() - in);
}

// A start in front of one object of constellation `index` of `s` (loaded from the generated
// text, so that it is what the file gives), from which the simulator's detector finds it.
RobotStart findStart(const Scenario& s, std::size_t index, MeshLibrary& meshes,
                     std::string& faced) {
  const Constellation& c = s.constellations[index];
  const auto world = buildRunWorld(s, c, meshes);
  std::mt19937_64 rng(s.parameters.seed + 1000 * static_cast<unsigned long long>(c.number));
  std::string failure;
  for (int draw = 0; draw < kStartDraws; ++draw) {
    if (const auto start = drawStart(s, c, *world, meshes, rng, failure)) {
      faced = start->object;
      return start->start;
    }
  }
  throw std::runtime_error("constellation " + std::to_string(c.number) +
                           ": no robot start found (" + failure + ")");
}

std::string header(const FromRecordingOptions& o) {
  return "Generated from a recording of the original ASR system by\n  " + o.command +
         "\nDo not edit: regenerate it. The world (tables, shelves, racks, room) is inferred from\n"
         "where the recorded objects stand; constellation k holds pattern k's objects at one\n"
         "recorded set (docs/recordings.md).\n";
}

}  // namespace

std::string defaultObjectTypesFile() { return std::string(ASR_ASSET_DIR) + "/asr-objects.yaml"; }

FromRecordingResult scenarioFromRecording(const FromRecordingOptions& options,
                                          MeshLibrary& meshes) {
  std::vector<std::string> type_names, instance_ids;
  std::vector<ism::Demonstration> demos;
  try {
    demos = loadRecordings(options.recording, type_names, instance_ids);
  } catch (const RecordingError& e) {
    throw FromRecordingError(e.what());
  }
  if (demos.empty())
    throw FromRecordingError("ASR recording '" + options.recording +
                             "': no recorded patterns (table recorded_patterns is empty)");
  const auto chosen = chooseScenes(demos, options.scenes, options.recording);
  std::vector<ObjectType> file_types;
  try {
    file_types = loadObjectTypesFile(options.types_file);
  } catch (const ScenarioError& e) {
    throw FromRecordingError(e.what());
  }

  const std::filesystem::path out = std::filesystem::absolute(options.output).lexically_normal();
  const std::filesystem::path recording =
      std::filesystem::absolute(options.recording).lexically_normal();
  FromRecordingResult result;
  Scenario s;
  s.name = out.stem().string();
  s.robot = mildRobot();
  // The recorded objects' boxes (of L-shaped marker mounts, of plates under cutlery) overlap
  // where the real objects do not; furniture and walls stay checked.
  s.world.objects_may_overlap = true;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const ism::Demonstration& demo = *chosen[k];
    SceneDemonstration scene;
    scene.name = demo.scene_name;
    scene.recording_path = recording.string();
    scene.recording_pattern = demo.scene_name;
    s.scenes.push_back(scene);
    Constellation c;
    c.number = static_cast<int>(k) + 1;
    int set = 0;
    c.objects = objectsAtSet(demo, options.set, type_names, instance_ids, options.recording, set);
    c.description = demo.scene_name + " at recorded set " + std::to_string(set);
    c.present_scenes = {demo.scene_name};  // pattern k's objects, and those markPresentScenes adds
    s.constellations.push_back(c);
  }
  markPresentScenes(s.constellations, chosen, type_names, instance_ids);
  s.object_types = typesFor(s.constellations, file_types, options.types_file, result.warnings);
  reorient(s, recordedUp(chosen), result.warnings);  // before the world is inferred
  const Eigen::Vector2d corner = inferWorld(s);
  // A provisional start in the free margin; the loaded scenario then places the real ones.
  for (Constellation& c : s.constellations) c.robot_start = {corner.x(), corner.y(), 0};

  const Scenario provisional =
      loadScenarioFromString(scenarioYaml(s, header(options), out.parent_path()), out.string());
  for (std::size_t k = 0; k < s.constellations.size(); ++k) {
    std::string faced;
    s.constellations[k].robot_start = findStart(provisional, k, meshes, faced);
    s.constellations[k].description += "; the robot starts in front of " + faced;
  }
  result.yaml = scenarioYaml(s, header(options), out.parent_path());
  const Scenario final_scenario = loadScenarioFromString(result.yaml, out.string());
  const auto problems = checkScenarioGeometry(final_scenario, meshes);
  if (!problems.empty()) {
    std::string what = "the scenario made from '" + options.recording + "' is not valid:";
    for (const auto& d : problems) what += "\n  " + d.key_path + ": " + d.message;
    throw std::runtime_error(what);
  }
  return result;
}

}  // namespace asr::sim
