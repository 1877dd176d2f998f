#include "sim/figures/views_overview.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/geometry/camera_convention.h"
#include "core/geometry/frustum.h"
#include "core/robot/kinematics.h"
#include "sim/render/shape_vertices.h"
#include "sim/render/snapshot_style.h"
#include "sim/render/step_overview.h"

namespace asr::sim {
namespace {

constexpr double kViewArrow = 0.4;     // m, from the pivot along the view direction
constexpr double kBaseDot = 0.06;      // m, radius of a view's base position on the floor
constexpr double kFloorLayer = 0.012;  // m, floor marks above the floor grid

// A 3D arrow of `length` from `from` along unit `dir` with a two-stroke head in the vertical
// plane through it (or the xz plane when it points straight up or down).
void append3dArrow(Vertices& out, const Eigen::Vector3d& from, const Eigen::Vector3d& dir,
                   double length) {
  const Eigen::Vector3d tip = from + length * dir;
  Eigen::Vector3d side = dir.cross(Eigen::Vector3d::UnitZ()).cross(dir);
  if (side.norm() < 1e-6) side = Eigen::Vector3d::UnitX();
  side.normalize();
  const Eigen::Vector3d back = tip - 0.3 * length * dir;
  out.insert(out.end(),
             {from, tip, tip, back + 0.15 * length * side, tip, back - 0.15 * length * side});
}

}  // namespace

Image renderViewsOverview(Renderer& r, SceneMeshes& m, const StepScene& scene,
                          const ViewsPicture& picture, const OverviewView& base, int width,
                          int height) {
  const Scenario& s = scene.scenario;
  const CameraMount& mount = s.robot.mount;
  std::vector<Eigen::Vector3d> content;
  for (const PlacedObject& o : scene.constellation.objects) content.push_back(o.X_WO.translation());
  for (const double dx : {-1.0, 1.0})  // the start's circle, the robot's radius round it
    for (const double dy : {-1.0, 1.0})
      content.emplace_back(picture.start.x + dx * s.robot.radius,
                           picture.start.y + dy * s.robot.radius, 0.0);
  Vertices arrows, pillars, frustums, dots;
  for (const RobotConfiguration& c : picture.views) {
    const CameraPoses cams = cameraPoses(mount, c);
    const Eigen::Vector3d p = cams.X_WP.translation();
    append3dArrow(arrows, p, viewDirection(cams.X_WP), kViewArrow);
    pillars.insert(pillars.end(), {Eigen::Vector3d(c.x, c.y, kFloorLayer), p});
    appendDisc(dots, {c.x, c.y}, kBaseDot, kFloorLayer, 10);
    if (picture.frustums) {
      const Vertices edges = frustumEdges(Frustum(cams.X_WL, s.robot.frustum));
      frustums.insert(frustums.end(), edges.begin(), edges.end());
    }
    content.push_back(p);
    content.push_back(p + kViewArrow * viewDirection(cams.X_WP));  // the arrow's tip
    content.emplace_back(c.x, c.y, 0.0);
  }
  const OverviewView view = fittedView(content, base, width, height);
  r.beginFrame(overviewCamera(s, view, width, height), style::kBackground, width, height);
  drawWorld(r, m, s, scene.constellation);
  drawSceneRelations(r, m, picture.scenes);
  if (!dots.empty()) r.drawTriangles(dots, picture.view_color);
  r.drawLines(pillars, style::withAlpha(picture.view_color, 0.5f), 1.0f);
  r.drawLines(frustums, picture.view_color, 1.0f);
  r.drawLines(arrows, picture.view_color, 2.5f);
  Vertices start;
  appendCircle(start, {picture.start.x, picture.start.y}, s.robot.radius, kFloorLayer);
  appendArrow(start, {picture.start.x, picture.start.y},
              {std::cos(picture.start.heading), std::sin(picture.start.heading)},
              1.5 * s.robot.radius, kFloorLayer);
  r.drawLines(start, style::kCurrentView, 3.0f);
  return r.endFrame();
}

}  // namespace asr::sim
