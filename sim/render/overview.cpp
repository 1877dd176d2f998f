#include "sim/render/overview.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"
#include "core/geometry/stereo_frustum.h"
#include "core/world/furniture_geometry.h"
#include "sim/render/printf_format.h"
#include "sim/render/shape_vertices.h"
#include "sim/render/snapshot_style.h"

namespace asr::sim {
namespace {

const Rgba kStartViewColor{0.9f, 0.1f, 0.1f, 1.0f};

// A wall as pictures from above draw it: cut at knee height.
SolidPart cutAway(SolidPart part) {
  const double cut = std::min(kWallCutHeight, part.box.size.z());
  part.box.X_WB.translation().z() = cut / 2;
  part.box.size.z() = cut;
  return part;
}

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
  for (const SolidPart& part : wallParts(s.world)) {
    drawBox(r, m, walls == Walls::Full ? part.box : cutAway(part).box, part.color);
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

RenderCamera overviewCamera(const Scenario& s, const OverviewView& view, int width, int height) {
  const double far = 4.0 * (s.world.room_size.norm() + (view.eye_W - view.target_W).norm());
  return RenderCamera::lookAt(view.eye_W, view.target_W, view.fovy,
                              static_cast<double>(width) / height, 0.05, far);
}

OverviewView framedView(const std::vector<Eigen::Vector3d>& points, const OverviewView& base,
                        int width, int height, double margin_px) {
  if (points.empty()) throw std::invalid_argument("framedView: no points to frame");
  if (!(margin_px >= 0 && 2 * margin_px < std::min(width, height)))
    throw std::invalid_argument("framedView: a margin of " + std::to_string(margin_px) +
                                " px leaves nothing of a " + std::to_string(width) + " x " +
                                std::to_string(height) + " frame");
  // The camera's axes in the world, as lookAt builds them: image right (-y_C) and up (z_C), then
  // forward (x_C).
  const Eigen::Matrix3d R_WC = RenderCamera::lookAtRotation(base.eye_W, base.target_W);
  const std::array<Eigen::Vector3d, 2> side{-R_WC.col(1), R_WC.col(2)};
  const Eigen::Vector3d forward = R_WC.col(0);
  // Tangents of the half angles the points may fill: the field of view less the margins.
  const double tan_y = std::tan(base.fovy / 2);
  const std::array<double, 2> tan_half{tan_y * width / height * (1 - 2 * margin_px / width),
                                       tan_y * (1 - 2 * margin_px / height)};

  // Point p is in the frame along side axis a when |(p - c).a| <= t (p - c).forward for the
  // camera at c. Per axis, the two extreme points fix how far back (c.forward) the camera must
  // stand; the axis that needs it farther binds.
  std::array<double, 2> a_plus{}, a_minus{};
  double depth = std::numeric_limits<double>::infinity();  // c.forward
  for (int k = 0; k < 2; ++k) {
    a_plus[k] = a_minus[k] = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : points) {
      a_plus[k] = std::max(a_plus[k], p.dot(side[k]) - tan_half[k] * p.dot(forward));
      a_minus[k] = std::max(a_minus[k], -p.dot(side[k]) - tan_half[k] * p.dot(forward));
    }
    depth = std::min(depth, -(a_plus[k] + a_minus[k]) / (2 * tan_half[k]));
  }
  for (const Eigen::Vector3d& p : points) {
    if (!(p.dot(forward) - depth > 1e-9)) {
      throw std::invalid_argument("framedView: the points lie on one line of sight");
    }
  }
  // Along each axis, c.a is where the extreme points' image coordinates are opposite, found by
  // bisection between the two positions where either one touches the frame's edge (one value
  // on the binding axis); the sum of the extremes falls as c.a grows.
  Eigen::Vector3d eye_W = depth * forward;
  for (int k = 0; k < 2; ++k) {
    const auto imbalance = [&](double c_a) {
      double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min;
      for (const Eigen::Vector3d& p : points) {
        const double u = (p.dot(side[k]) - c_a) / (p.dot(forward) - depth);
        u_min = std::min(u_min, u);
        u_max = std::max(u_max, u);
      }
      return u_min + u_max;
    };
    double lo = a_plus[k] + tan_half[k] * depth, hi = -a_minus[k] - tan_half[k] * depth;
    for (int i = 0; i < 60; ++i) {
      const double mid = (lo + hi) / 2;
      (imbalance(mid) > 0 ? lo : hi) = mid;
    }
    eye_W += (lo + hi) / 2 * side[k];
  }
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  OverviewView v = base;
  v.eye_W = eye_W;
  v.target_W = eye_W + (box.center() - eye_W).dot(forward) * forward;
  return v;
}

OverviewView fittedView(const std::vector<Eigen::Vector3d>& points, const OverviewView& base,
                        int width, int height) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  if (box.isEmpty()) box.extend(base.target_W);
  // At least a 0.5 m radius: the box's centre 0.5 m out along every axis is framed too.
  std::vector<Eigen::Vector3d> framed = points;
  for (int axis = 0; axis < 3; ++axis)
    for (const double sign : {-0.5, 0.5})
      framed.push_back(box.center() + sign * Eigen::Vector3d::Unit(axis));
  return framedView(framed, base, width, height, 0.03 * std::min(width, height));
}

Eigen::AlignedBox3d furnitureBounds(const Furniture& f, SceneMeshes& meshes) {
  if (f.kind == FurnitureKind::Mesh) {
    const Eigen::AlignedBox3d b_F = meshes.meshBounds(f.mesh_path);
    return OrientedBox{f.X_WF * Eigen::Translation3d(b_F.center()), b_F.sizes()}.worldBounds();
  }
  Eigen::AlignedBox3d b;
  for (const SolidPart& part : furnitureParts(f)) b.extend(part.box.worldBounds());
  return b;
}

Image renderOverviewScene(Renderer& r, SceneMeshes& m, const Scenario& s, const Constellation& c,
                          const OverviewView& view, int width, int height) {
  r.beginFrame(overviewCamera(s, view, width, height), style::kBackground, width, height);
  drawWorld(r, m, s, c);
  drawRobot(r, m, s, configurationOf(c.robot_start), kStartViewColor);
  return r.endFrame();
}

OverviewView framedOverviewView(const Scenario& s, const Constellation& c, SceneMeshes& m,
                                int width, int height) {
  const OverviewView base = defaultOverviewView(s);
  // What the frame must hold: the walls as drawn, the furniture, the robot up to its cameras
  // and the metre marks outside the walls, whose labels go in the margin.
  std::vector<Eigen::Vector3d> content;
  const auto addBox = [&](const Eigen::AlignedBox3d& b) {
    for (int i = 0; i < 8; ++i) {
      content.push_back(b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    }
  };
  addBox(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(),
                             Eigen::Vector3d(s.world.room_size.x(), s.world.room_size.y(), 0)));
  for (const SolidPart& part : wallParts(s.world)) addBox(cutAway(part).box.worldBounds());
  for (const Furniture& f : s.world.furniture) addBox(furnitureBounds(f, m));
  const RobotConfiguration start = configurationOf(c.robot_start);
  content.emplace_back(start.x, start.y, 0.0);
  content.push_back(cameraPoses(s.robot.mount, start).X_WP.translation());
  for (const WorldLabel& l : overviewWorldLabels(s, c, m, base.target_W - base.eye_W)) {
    if (l.kind == LabelKind::Metre) content.push_back(l.anchor_W);
  }
  // height / 40 (18 px at 720), at least 4 px, at most a quarter of a tiny frame's side.
  const double margin = std::min(std::max(4.0, height / 40.0), std::min(width, height) / 4.0);
  return framedView(content, base, width, height, margin);
}

OverviewPicture renderOverview(Renderer& r, SceneMeshes& m, const Scenario& s,
                               const Constellation& c, int width, int height) {
  OverviewPicture picture;
  picture.view = framedOverviewView(s, c, m, width, height);
  picture.scene = renderOverviewScene(r, m, s, c, picture.view, width, height);
  const RobotStart& rs = c.robot_start;
  const std::vector<TextLine> title{TextLine(textf("%s, constellation %d: %zu objects",
                                                   s.name.c_str(), c.number, c.objects.size())),
                                    TextLine(textf("robot start (%.2f, %.2f) m, heading %.0f deg",
                                                   rs.x, rs.y, radToDeg(rs.heading)))};
  const std::vector<TextLine> legend{
      TextLine("start view pair's frustums", toRgba8(kStartViewColor)),
      TextLine("floor grid: 1 m")};
  picture.labels = layoutOverviewLabels(
      title, legend, overviewWorldLabels(s, c, m, picture.view.target_W - picture.view.eye_W),
      overviewCamera(s, picture.view, width, height), picture.scene);
  return picture;
}

VectorCanvas overviewCanvas(const OverviewPicture& picture) {
  const Image& scene = picture.scene;
  VectorCanvas canvas(scene.width, scene.height);
  canvas.image(scene, 0, 0, scene.width, scene.height);
  drawLabels(canvas, picture.labels);
  return canvas;
}

}  // namespace asr::sim
