#include "sim/render/overview.h"

#include <algorithm>

#include "core/geometry/camera_convention.h"
#include "core/geometry/stereo_frustum.h"
#include "core/world/furniture_geometry.h"
#include "sim/render/shape_vertices.h"
#include "sim/render/snapshot_style.h"

namespace asr::sim {
namespace {

const Rgba kStartViewColor{0.9f, 0.1f, 0.1f, 1.0f};

void drawBox(Renderer& r, SceneMeshes& m, const OrientedBox& box, const Rgba& color) {
  r.drawMesh(m.unitBox(), box.X_WB, color, box.size);
}

void drawFloor(Renderer& r, SceneMeshes& m, const World& w) {
  const Eigen::Vector3d size(w.room_size.x(), w.room_size.y(), 0.01);
  drawBox(r, m, OrientedBox{makePlanarPose(size.x() / 2, size.y() / 2, 0, -0.005), size},
          style::kFloor);
  // A 1 m grid gives the picture a scale.
  std::vector<Eigen::Vector3d> lines;
  for (double x = 1; x < w.room_size.x(); x += 1)
    lines.insert(lines.end(), {{x, 0, 0.002}, {x, w.room_size.y(), 0.002}});
  for (double y = 1; y < w.room_size.y(); y += 1)
    lines.insert(lines.end(), {{0, y, 0.002}, {w.room_size.x(), y, 0.002}});
  r.drawLines(lines, style::kFloorGrid, 1.0f);
}

}  // namespace

OverviewView defaultOverviewView(const Scenario& s) {
  const auto& rp = s.parameters.render;
  const Eigen::Vector3d room = s.world.room_size;
  OverviewView v;
  v.target_W = rp.overview_target.value_or(Eigen::Vector3d(room.x() / 2, room.y() / 2, 0.5));
  v.eye_W = rp.overview_eye.value_or(
      Eigen::Vector3d(room.x() / 2, -0.35 * room.y(), 0.9 * std::max(room.x(), room.y())));
  v.fovy = rp.overview_fovy;
  return v;
}

void drawWorld(Renderer& r, SceneMeshes& m, const Scenario& s, const Constellation& c,
               Walls walls) {
  drawFloor(r, m, s.world);
  for (auto part : wallParts(s.world)) {
    if (walls == Walls::Full) {
      drawBox(r, m, part.box, part.color);
      continue;
    }
    const double cut = std::min(kWallCutHeight, part.box.size.z());
    part.box.X_WB.translation().z() = cut / 2;
    part.box.size.z() = cut;
    drawBox(r, m, part.box, part.color);
  }
  for (const auto& f : s.world.furniture) {
    if (f.kind == FurnitureKind::Mesh) {
      r.drawMesh(m.mesh(f.mesh_path), f.X_WF, f.color);
      continue;
    }
    for (const auto& part : furnitureParts(f)) drawBox(r, m, part.box, part.color);
  }
  for (const auto& placed : c.objects) {
    const ObjectType* type = s.findType(placed.type);
    if (type == nullptr) continue;  // loadScenario rejects unknown types
    const auto d = m.objectType(*type);
    r.drawMesh(d.mesh, placed.X_WO * d.X_OM, type->color, d.scale);
  }
}

void drawRobot(Renderer& r, SceneMeshes& m, const Scenario& s, const RobotConfiguration& config,
               const std::optional<Rgba>& frustum_color) {
  const Pose3 X_WR = basePose(config);
  r.drawMesh(m.robotPart(RobotPart::Base), X_WR, style::kRobot);
  const Pose3 X_WT = X_WR * Eigen::Translation3d(s.robot.mount.ptu_position_R);
  r.drawMesh(m.robotPart(RobotPart::Ptu), X_WT * panTiltRotation(config.pan, config.tilt),
             style::kPtu);
  const CameraPoses cams = cameraPoses(s.robot.mount, config);
  r.drawMesh(m.robotPart(RobotPart::StereoCamera), cams.X_WP, style::kPtu);
  if (!frustum_color) return;
  for (const Pose3* X : {&cams.X_WL, &cams.X_WRc})
    r.drawLines(frustumEdges(Frustum(*X, s.robot.frustum)), *frustum_color, 2.0f);
}

Image renderOverview(Renderer& r, SceneMeshes& m, const Scenario& s, const Constellation& c,
                     const OverviewView& view, int width, int height) {
  const double far = 4.0 * (s.world.room_size.norm() + (view.eye_W - view.target_W).norm());
  const double aspect = static_cast<double>(width) / height;
  r.beginFrame(RenderCamera::lookAt(view.eye_W, view.target_W, view.fovy, aspect, 0.05, far),
               Rgba{1.0f, 1.0f, 1.0f, 1.0f}, width, height);
  drawWorld(r, m, s, c);
  drawRobot(r, m, s, configurationOf(c.robot_start), kStartViewColor);
  return r.endFrame();
}

}  // namespace asr::sim
