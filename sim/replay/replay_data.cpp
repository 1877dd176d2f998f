#include "sim/replay/replay_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"
#include "core/robot/kinematics.h"
#include "core/world/furniture_geometry.h"
#include "sim/render/overview.h"
#include "sim/render/printf_format.h"
#include "sim/render/scene_meshes.h"
#include "sim/render/snapshot_captions.h"
#include "sim/render/snapshot_style.h"

namespace asr::sim {
namespace {

using Json = nlohmann::ordered_json;

// Rounded to 1 / scale; a division, not a multiplication by the unit, so that the JSON holds the
// short decimal ("2.345", not "2.3450000000000002"). Never "-0".
double rounded(double v, double scale) {
  const double r = std::round(v * scale) / scale;
  return r == 0 ? 0.0 : r;
}
double mm(double v) { return rounded(v, 1e3); }

Json point(const Eigen::Vector3d& p) { return Json::array({mm(p.x()), mm(p.y()), mm(p.z())}); }

// [x, y, z, qw, qx, qy, qz], the quaternion with w >= 0.
Json pose(const Pose3& X) {
  Eigen::Quaterniond q(X.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d& t = X.translation();
  return Json::array({mm(t.x()), mm(t.y()), mm(t.z()), rounded(q.w(), 1e4), rounded(q.x(), 1e4),
                      rounded(q.y(), 1e4), rounded(q.z(), 1e4)});
}

// [x, y, heading, pan, tilt], metres and radians.
Json configuration(const RobotConfiguration& c) {
  return Json::array(
      {mm(c.x), mm(c.y), rounded(c.heading, 1e4), rounded(c.pan, 1e4), rounded(c.tilt, 1e4)});
}

std::string hex(const Rgba& c) {
  const auto byte = [](float v) {
    return static_cast<int>(std::lround(255.0f * std::clamp(v, 0.0f, 1.0f)));
  };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

// Every mesh the page draws, once, by path: positions to 0.1 mm and triangle indices (the page
// computes the normals), per-vertex colours when the file has them.
class MeshTable {
 public:
  explicit MeshTable(MeshLibrary& library) : library_(library) {}

  int add(const std::string& path) {
    if (const auto it = index_.find(path); it != index_.end()) return it->second;
    const TriangleMesh& m = library_.get(path);
    Json positions = Json::array(), indices = Json::array(), colors = Json::array();
    for (const Eigen::Vector3f& p : m.positions)
      for (int k = 0; k < 3; ++k) positions.push_back(rounded(p[k], 1e4));
    for (const std::uint32_t i : m.indices) indices.push_back(i);
    for (const Eigen::Vector4f& c : m.colors)
      for (int k = 0; k < 3; ++k) colors.push_back(rounded(c[k], 1e3));
    Json mesh = {{"positions", positions}, {"indices", indices}};
    if (!m.colors.empty()) mesh["colors"] = colors;
    list_.push_back(mesh);
    return index_[path] = static_cast<int>(list_.size()) - 1;
  }
  const Json& json() const { return list_; }

 private:
  MeshLibrary& library_;
  std::map<std::string, int> index_;
  Json list_ = Json::array();
};

Json colors() {
  return {{"floor", hex(style::kFloor)},
          {"grid", hex(style::kFloorGrid)},
          {"robot", hex(style::kRobot)},
          {"ptu", hex(style::kPtu)},
          {"view", hex(style::kNextBestView)},
          {"line_of_sight", hex(style::kLineOfSight)},
          {"detected", hex(style::kDetected)},
          {"path", hex(style::kPath)},
          {"relation_complete", hex(style::kRelationComplete)},
          {"relation_empty", hex(style::kRelationEmpty)},
          {"grey", hex(style::kMapUnknown)}};
}

Json box(const OrientedBox& b, const Rgba& color) {
  return {{"pose", pose(b.X_WB)}, {"size", point(b.size)}, {"color", hex(color)}};
}

Json furniture(const World& world, MeshTable& meshes) {
  Json out = Json::array();
  for (const Furniture& f : world.furniture) {
    if (f.kind == FurnitureKind::Mesh) {
      out.push_back(
          {{"mesh", meshes.add(f.mesh_path)}, {"pose", pose(f.X_WF)}, {"color", hex(f.color)}});
      continue;
    }
    for (const SolidPart& part : furnitureParts(f)) out.push_back(box(part.box, part.color));
  }
  return out;
}

// By the run's type ids, which detections and predictions name.
Json types(const IdentityCatalogue& catalogue, MeshTable& meshes) {
  Json out = Json::array();
  for (int t = 0; t < catalogue.typeCount(); ++t) {
    const ObjectType& type = catalogue.type(TypeId{t});
    const Eigen::AlignedBox3d b = type.boxO();
    Json lines = Json::array();
    for (const Eigen::Vector3d& l : type.lines_of_sight)
      lines.push_back({rounded(l.x(), 1e4), rounded(l.y(), 1e4), rounded(l.z(), 1e4)});
    out.push_back({{"name", type.name},
                   {"color", hex(type.color)},
                   {"mesh", type.mesh_path.empty() ? -1 : meshes.add(type.mesh_path)},
                   {"box",
                    {mm(b.min().x()), mm(b.min().y()), mm(b.min().z()), mm(b.max().x()),
                     mm(b.max().y()), mm(b.max().z())}},
                   {"lines", lines}});
  }
  return out;
}

// Base, pan-tilt unit and stereo head, as overview.cpp's drawRobot places them.
Json robotPoses(const CameraMount& mount, const RobotConfiguration& c) {
  const Pose3 X_WR = basePose(c);
  const Pose3 X_WT =
      X_WR * Eigen::Translation3d(mount.ptu_position_R) * panTiltRotation(c.pan, c.tilt);
  return Json::array({pose(X_WR), pose(X_WT), pose(cameraPoses(mount, c).X_WP)});
}

Json viewPair(const CameraPoses& cameras) {
  return Json::array({pose(cameras.X_WL), pose(cameras.X_WRc)});
}

Json detections(const IdentityCatalogue& catalogue, const std::vector<Detection>& found) {
  Json out = Json::array();
  for (const Detection& d : found)
    out.push_back({{"name", catalogue.objectName(d.object)},
                   {"type", catalogue.typeOf(d.object).value},
                   {"pose", pose(d.X_WO)}});
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out.empty() ? "nothing" : out;
}

// The caption of a view without a step record (strategies other than ASR, ASR's first look).
Json viewCaption(const IdentityCatalogue& catalogue, const ViewRecord& v, std::size_t number,
                 std::size_t views) {
  std::vector<std::string> searched, detected;
  for (const TypeId t : v.searched_types) searched.push_back(catalogue.typeName(t));
  for (const Detection& d : v.detections) detected.push_back(catalogue.objectName(d.object));
  const RobotConfiguration& c = v.reached;
  return Json::array(
      {textf("View %zu of %zu", number, views), textf("simulated time %.1f s", v.sim_time_s),
       textf("reached (%.2f, %.2f) m, heading %.0f deg", c.x, c.y, radToDeg(c.heading)),
       textf("  pan %.0f deg, tilt %.0f deg", radToDeg(c.pan), radToDeg(c.tilt)),
       "searched: " + joined(searched), "detected: " + joined(detected)});
}

Json caption(const std::vector<TextLine>& lines) {
  Json out = Json::array();
  for (const TextLine& line : lines) out.push_back(line.text);
  return out;
}

// [type, pose, seen from the NBV (0/1), active flag per line of sight ("1101")].
Json predictions(const StepRecord& step) {
  Json out = Json::array();
  if (!step.predictions) return out;
  const auto& poses = step.predictions->poses();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const nbv::PredictedPose& p = poses[i];
    std::string active;
    for (const std::uint8_t a : p.active) active += a ? '1' : '0';
    const int seen = i < step.seen_from_nbv.size() ? step.seen_from_nbv[i] : 0;
    out.push_back({step.predictions->types()[static_cast<std::size_t>(p.type)].id, pose(p.X_WB),
                   seen, active});
  }
  return out;
}

Json scenes(const StepRecord& step) {
  Json out = Json::array();
  for (const SceneSnapshot& s : step.scenes) {
    Json matched = Json::array();
    for (const Detection& d : s.matched) matched.push_back(point(d.X_WO.translation()));
    out.push_back(
        {{"name", s.name},
         {"color", hex(style::relationColor(static_cast<int>(s.matched.size()), s.missing))},
         {"reference", point(s.X_WF.translation())},
         {"matched", matched}});
  }
  return out;
}

Json stepJson(const StepRecord& step) {
  return {{"number", step.step},
          {"state", step.state},
          {"predictions", predictions(step)},
          {"scenes", scenes(step)}};
}

Json summary(const ReplayRun& run) {
  const RunReport& r = run.report;
  Json lines = Json::array();
  lines.push_back(textf("%s, constellation %d, strategy %s", run.name.c_str(),
                        run.constellation.number, run.strategy.c_str()));
  if (run.oracle) lines.push_back("oracle: a bound that sees the ground truth");
  lines.push_back(textf("%s after %zu views", outcomeName(r.outcome), r.views.size()));
  lines.push_back(textf("%zu objects found, %.1f s simulated, %.1f m driven", r.found.size(),
                        r.sim_time_s, r.distance_m));
  for (const SceneResult& s : r.scenes) {
    if (!s.asked) continue;
    const char* verdict = s.verdict ? toString(*s.verdict) : s.complete ? "complete" : "incomplete";
    lines.push_back(textf("scene %s: %s, confidence %.2f", s.name.c_str(), verdict, s.confidence));
  }
  return lines;
}

}  // namespace

std::string replayTitle(const ReplayRun& run) {
  return textf("%s, constellation %d: %s", run.name.c_str(), run.constellation.number,
               run.strategy.c_str());
}

std::string replayDataJson(const ReplayRun& run, MeshLibrary& library) {
  const Scenario& s = run.scenario;
  const RunReport& r = run.report;
  const IdentityCatalogue& catalogue = *r.catalogue;
  const CameraMount& mount = s.robot.mount;
  MeshTable meshes(library);

  Json out;
  out["format"] = 1;
  out["title"] = replayTitle(run);
  out["summary"] = summary(run);
  out["room"] = point(s.world.room_size);
  out["wall_cut"] = kWallCutHeight;
  const OverviewView camera = defaultOverviewView(s);
  out["camera"] = {{"eye", point(camera.eye_W)},
                   {"target", point(camera.target_W)},
                   {"fovy", rounded(camera.fovy, 1e4)}};
  out["colors"] = colors();
  out["frustum"] = {{"fovx", rounded(s.robot.frustum.fovx, 1e4)},
                    {"fovy", rounded(s.robot.frustum.fovy, 1e4)},
                    {"ncp", mm(s.robot.frustum.ncp)},
                    {"fcp", mm(s.robot.frustum.fcp)}};
  Json walls = Json::array();
  for (const SolidPart& part : wallParts(s.world)) walls.push_back(box(part.box, part.color));
  out["walls"] = walls;
  out["furniture"] = furniture(s.world, meshes);
  out["types"] = types(catalogue, meshes);
  Json objects = Json::array();
  for (const PlacedObject& o : run.constellation.objects) {
    const auto type = catalogue.findType(o.type);
    if (!type) continue;  // a type the run's catalogue lacks cannot stand in its world
    objects.push_back(
        {{"name", o.type + "/" + o.id}, {"type", type->value}, {"pose", pose(o.X_WO)}});
  }
  out["objects"] = objects;
  const std::string robot_dir = projectAssetDir() + "/robot/";
  out["robot"] = {{"base", meshes.add(robot_dir + "mild_base.obj")},
                  {"ptu", meshes.add(robot_dir + "ptu.obj")},
                  {"head", meshes.add(robot_dir + "stereo_camera.obj")},
                  {"start", robotPoses(mount, configurationOf(run.constellation.robot_start))}};
  Json path = Json::array();
  for (const Eigen::Vector2d& p : r.path_W) path.insert(path.end(), {mm(p.x()), mm(p.y())});
  out["path"] = path;

  std::map<int, const StepRecord*> step_of_view;
  for (const StepRecord& step : run.steps) step_of_view[step.view] = &step;
  Json views = Json::array();
  for (std::size_t i = 0; i < r.views.size(); ++i) {
    const ViewRecord& v = r.views[i];
    const CameraPoses cameras = cameraPoses(mount, v.reached);
    Json view = {{"reached", configuration(v.reached)},
                 {"robot", robotPoses(mount, v.reached)},
                 {"cameras", viewPair(cameras)},
                 {"detected", detections(catalogue, v.detections)},
                 {"path_end", v.path_end}};
    const auto step = step_of_view.find(static_cast<int>(i) + 1);
    if (step != step_of_view.end()) {
      view["caption"] =
          caption(stepCaption(*step->second, textf("view %zu of %zu", i + 1, r.views.size())));
      view["step"] = stepJson(*step->second);
    } else {
      view["caption"] = viewCaption(catalogue, v, i + 1, r.views.size());
    }
    views.push_back(view);
  }
  out["views"] = views;
  // Meshes last: the largest field, read by index.
  out["meshes"] = meshes.json();
  return out.dump();
}

}  // namespace asr::sim
