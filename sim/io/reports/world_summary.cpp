#include "sim/io/reports/world_summary.h"

#include <nlohmann/json.hpp>

#include "core/robot/kinematics.h"

namespace asr::sim {
namespace {

using nlohmann::ordered_json;

ordered_json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

ordered_json pose(const Pose3& X) {
  const Eigen::Quaterniond q = orientationOf(X);
  return {{"position", vec(X.translation())}, {"orientation", {q.w(), q.x(), q.y(), q.z()}}};
}

double deg(double rad) { return rad * 180.0 / M_PI; }

}  // namespace

std::string worldSummaryJson(const Scenario& s, const Constellation& c, const CollisionWorld& w,
                             const RenderInfo& render, const std::vector<OutputFile>& outputs,
                             const std::vector<SceneResult>& answer) {
  ordered_json j;
  j["asr_sim_version"] = "0.1.0";
  j["scenario"] = s.name;
  j["source"] = s.source_path;
  j["constellation"] = c.number;
  j["description"] = c.description;
  j["seed"] = s.parameters.seed;

  ordered_json types = ordered_json::array();
  for (const auto& t : s.object_types) types.push_back(t.name);
  j["world"] = {{"room_size", vec(s.world.room_size)},
                {"furniture", s.world.furniture.size()},
                {"static_bodies", w.staticBodyCount()},
                {"objects", w.objectCount()},
                {"object_types", types}};

  ordered_json objects = ordered_json::array();
  for (const auto& o : c.objects) {
    ordered_json e = {{"type", o.type}, {"id", o.id}};
    e.update(pose(o.X_WO));
    objects.push_back(e);
  }
  j["objects"] = objects;

  const RobotConfiguration start = configurationOf(c.robot_start);
  const CameraPoses cams = cameraPoses(s.robot.mount, start);
  j["robot_start"] = {{"x", start.x},
                      {"y", start.y},
                      {"heading_deg", deg(start.heading)},
                      {"pan_deg", deg(start.pan)},
                      {"tilt_deg", deg(start.tilt)},
                      {"camera_pivot", pose(cams.X_WP)},
                      {"camera_left", pose(cams.X_WL)},
                      {"camera_right", pose(cams.X_WRc)}};

  ordered_json scenes = ordered_json::array();
  for (const auto& scene : s.scenes) {
    const std::size_t steps = scene.trajectories.empty() ? 0 : scene.trajectories[0].X_WO.size();
    ordered_json e = {
        {"name", scene.name}, {"objects", scene.trajectories.size()}, {"time_steps", steps}};
    if (!scene.recording_path.empty()) e["recording"] = scene.recording_path;
    scenes.push_back(e);
  }
  j["scenes"] = scenes;
  ordered_json answered = ordered_json::array();
  for (const SceneResult& r : answer) {
    ordered_json e = {{"name", r.name}, {"asked", r.asked}, {"complete", r.complete}};
    if (r.verdict) e["verdict"] = toString(*r.verdict);
    if (r.presence) e["presence"] = *r.presence;
    answered.push_back(e);
  }
  j["answer"] = answered;

  j["renderer"] = {{"gl_version", render.gl_version},
                   {"gl_renderer", render.gl_renderer},
                   {"width", render.width},
                   {"height", render.height},
                   {"msaa_samples", render.msaa_samples},
                   {"render_ms", render.render_ms}};
  ordered_json files = ordered_json::object();
  for (const auto& f : outputs) files[f.role] = f.file;
  j["outputs"] = files;
  return j.dump(2) + "\n";
}

}  // namespace asr::sim
