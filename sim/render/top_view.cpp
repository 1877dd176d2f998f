#include "sim/render/top_view.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/geometry/camera_convention.h"
#include "core/world/furniture_geometry.h"
#include "sim/render/printf_format.h"
#include "sim/render/shape_vertices.h"
#include "sim/render/snapshot_style.h"
#include "sim/render/step_overview.h"
#include "sim/render/text_overlay.h"

namespace asr::sim {
namespace {

// Overlays are drawn above everything in the room (the view looks down, larger z wins), each
// kind on its own layer, so the map never hides them and their order is fixed.
constexpr double kLayerGrid = 2.9;  // above the map and the furniture, under every overlay
constexpr double kLayerPredictions = 3.0;
constexpr double kLayerFrustums = 3.1;
constexpr double kLayerPath = 3.2;
constexpr double kLayerSamples = 3.3;  // + 0.01 per iteration
constexpr double kLayerBest = 3.8;
constexpr double kLayerRobot = 3.9;
constexpr double kPredictionDot = 0.018;  // m
constexpr double kViewArrow = 0.35;       // m

enum class MapClass { Free, TooClose, Occupied, Unknown };

Rgba classColor(MapClass c) {
  switch (c) {
    case MapClass::Free:
      return style::kMapFree;
    case MapClass::TooClose:
      return style::kMapInflated;
    case MapClass::Occupied:
      return style::kMapOccupied;
    case MapClass::Unknown:
      return style::kMapUnknown;
  }
  return style::kMapUnknown;
}

// One quad per run of equal cells in a row: a C2-sized map (200 x 200 cells) becomes a few
// thousand triangles.
TriangleMesh mapMesh(const OccupancyGrid& map, const OccupancyGrid& inflated) {
  TriangleMesh mesh;
  const auto classOf = [&](int ix, int iy) {
    switch (map.state(ix, iy)) {
      case CellState::Occupied:
        return MapClass::Occupied;
      case CellState::Unknown:
        return MapClass::Unknown;
      case CellState::Free:
        break;
    }
    return inflated.state(ix, iy) == CellState::Occupied ? MapClass::TooClose : MapClass::Free;
  };
  const double res = map.resolution();
  for (int iy = 0; iy < map.height(); ++iy) {
    for (int ix = 0; ix < map.width();) {
      const MapClass c = classOf(ix, iy);
      int end = ix + 1;
      while (end < map.width() && classOf(end, iy) == c) ++end;
      const Eigen::Vector2d lo = map.origin() + res * Eigen::Vector2d(ix, iy);
      const Eigen::Vector2d hi = map.origin() + res * Eigen::Vector2d(end, iy + 1);
      const auto first = static_cast<std::uint32_t>(mesh.positions.size());
      const Rgba rgba = classColor(c);
      for (const Eigen::Vector2d& corner :
           {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())}) {
        mesh.positions.emplace_back(static_cast<float>(corner.x()), static_cast<float>(corner.y()),
                                    0.0f);
        mesh.normals.push_back(Eigen::Vector3f::UnitZ());
        mesh.colors.emplace_back(rgba.r, rgba.g, rgba.b, 1.0f);
      }
      mesh.indices.insert(mesh.indices.end(),
                          {first, first + 1, first + 2, first, first + 2, first + 3});
      ix = end;
    }
  }
  return mesh;
}

Vertices flattened(Vertices v, double z) {
  for (Eigen::Vector3d& p : v) p.z() = z;
  return v;
}

void drawPairFootprint(Renderer& r, const Pose3& X_WL, const Pose3& X_WR,
                       const FrustumParams& frustum, const Rgba& color) {
  for (const Pose3* X : {&X_WL, &X_WR}) {
    r.drawLines(flattened(frustumEdges(Frustum(*X, frustum)), kLayerFrustums), color, 1.5f);
  }
}

void drawRobotFootprint(Renderer& r, const RobotConfiguration& c, double radius, const Rgba& color,
                        float width_px) {
  Vertices v;
  appendCircle(v, {c.x, c.y}, radius, kLayerRobot);
  appendArrow(v, {c.x, c.y}, {std::cos(c.heading), std::sin(c.heading)}, radius, kLayerRobot);
  r.drawLines(v, color, width_px);
}

void drawPredictionDots(Renderer& r, const StepRecord& step) {
  std::map<std::pair<int, bool>, Vertices> dots;  // (type, inside the NBV)
  for (std::size_t k = 0; k < step.predictions->size(); ++k) {
    const nbv::PredictedPose& pose = step.predictions->poses()[k];
    const Eigen::Vector3d p = pose.X_WB.translation();
    const bool inside = step.seen_from_nbv.at(k) != 0;
    appendDisc(dots[{pose.type, inside}], p.head<2>(), kPredictionDot, kLayerPredictions, 6);
  }
  for (const auto& [key, triangles] : dots) {
    const TypeId type{step.predictions->types()[key.first].id};
    Rgba color = step.catalogue->type(type).color;
    if (!key.second) color = style::withAlpha(color, 0.45f);
    r.drawTriangles(triangles, color);
  }
}

// A direct-search step: the surface points no view had covered (grey) and those near
// predictions of missing objects (the next-best-view colour), docs/asr-loop.md.
void drawSurfaceTargets(Renderer& r, const StepRecord& step) {
  Vertices uncovered, promising;
  for (const Eigen::Vector3d& p : step.uncovered_W)
    appendDisc(uncovered, p.head<2>(), kPredictionDot, kLayerPredictions, 6);
  for (const Eigen::Vector3d& p : step.promising_W)
    appendCircle(promising, p.head<2>(), 1.6 * kPredictionDot, kLayerPredictions + 0.001, 10);
  if (!uncovered.empty()) r.drawTriangles(uncovered, style::withAlpha(style::kPath, 0.6f));
  if (!promising.empty()) r.drawLines(promising, style::kNextBestView, 1.5f);
}

void drawIterations(Renderer& r, const nbv::NbvResult& result, double metres_per_px) {
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const nbv::IterationStep& it = result.steps[k];
    Vertices discs;
    const double radius = sampleDotRadius(it.hex_radius, metres_per_px);
    for (const Eigen::Vector2d& p : it.positions) {
      appendDisc(discs, p, radius, kLayerSamples + 0.01 * static_cast<double>(k), 8);
    }
    r.drawTriangles(discs, style::iterationColor(k));
  }
  // Best positions on top of all samples, outlined, with their view direction.
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const nbv::IterationStep& it = result.steps[k];
    if (!it.found) continue;
    const double z = kLayerBest + 0.01 * static_cast<double>(k);
    const Eigen::Vector2d p = it.best.X_WP.translation().head<2>();
    const double radius = std::max(0.035, 1.6 * sampleDotRadius(it.hex_radius, metres_per_px));
    Vertices disc, outline;
    appendDisc(disc, p, radius, z, 16);
    appendCircle(outline, p, radius, z + 0.001, 16);
    appendArrow(outline, p, viewDirection(it.best.X_WP).head<2>(), kViewArrow, z + 0.001);
    r.drawTriangles(disc, style::iterationColor(k));
    r.drawLines(outline, style::kOutline, 1.5f);
  }
}

// The spacing of the grid lines for a view `width_m` across: 1 m over a room, finer in a
// close-up (0.5, 0.25 or 0.1 m), about four lines or more across.
double gridSpacing(double width_m) {
  for (const double spacing : {1.0, 0.5, 0.25})
    if (width_m >= 4 * spacing) return spacing;
  return 0.1;
}

// The grid's line positions within [lo, hi]: whole multiples of `spacing`, computed from an
// integer count so that they carry no accumulated rounding.
std::vector<double> gridLines(double lo, double hi, double spacing) {
  std::vector<double> out;
  for (long k = std::lround(std::ceil(lo / spacing - 1e-9)); k * spacing <= hi + 1e-9; ++k)
    out.push_back(k * spacing);
  return out;
}

// Lines at every `spacing` across the part of the world shown (paper-ready top views have
// metric axes).
Vertices metreGrid(const Eigen::AlignedBox2d& shown, double spacing) {
  Vertices lines;
  for (const double x : gridLines(shown.min().x(), shown.max().x(), spacing))
    lines.insert(lines.end(), {{x, shown.min().y(), kLayerGrid}, {x, shown.max().y(), kLayerGrid}});
  for (const double y : gridLines(shown.min().y(), shown.max().y(), spacing))
    lines.insert(lines.end(), {{shown.min().x(), y, kLayerGrid}, {shown.max().x(), y, kLayerGrid}});
  return lines;
}

// Labels of the grid lines, in metres of the world frame: x along the bottom edge, y along the
// left edge, each on a small light panel; the first of each names its axis and unit.
std::vector<PictureLabel> metreGridLabels(const Image& image, const Eigen::AlignedBox2d& frame_W,
                                          double spacing, int font_px) {
  const TextPanelStyle style = lightLabelStyle(font_px);
  std::vector<PictureLabel> labels;
  const auto pixelOf = [&](const Eigen::Vector2d& p_W) {
    const Eigen::Vector2d u = (p_W - frame_W.min()).cwiseQuotient(frame_W.sizes());
    return Eigen::Vector2i(static_cast<int>(std::lround(u.x() * image.width)),
                           static_cast<int>(std::lround((1.0 - u.y()) * image.height)));
  };
  const int bottom = image.height - style.font_px - 2 * style.padding_px - 4;
  const auto label = [](double v, bool first, const char* axis) {
    const double shown = v == 0.0 ? 0.0 : v;  // no "-0"
    return first ? textf("%s %g m", axis, shown) : textf("%g", shown);
  };
  bool first = true;
  int free_from = 0;  // labels stay apart: one that would touch the last is left out
  for (const double x : gridLines(frame_W.min().x(), frame_W.max().x(), spacing)) {
    const int px = pixelOf({x, 0.0}).x() + 2;
    const std::vector<TextLine> text{TextLine(label(x, first, "x"))};
    const int w = measureTextPanel(text, style).width;
    if (px <= free_from || px + w >= image.width) continue;
    labels.push_back({text, px, bottom, style});
    free_from = px + w + style.font_px / 2;
    first = false;
  }
  first = true;
  int free_above = bottom - style.font_px;  // y labels go up from the x axis, apart likewise
  const int label_h = measureTextPanel({TextLine("0")}, style).height;
  for (const double y : gridLines(frame_W.min().y(), frame_W.max().y(), spacing)) {
    const int py = pixelOf({0.0, y}).y() + 2;
    if (py + label_h >= free_above || py <= 0) continue;
    labels.push_back({{TextLine(label(y, first, "y"))}, 2, py, style});
    free_above = py - style.font_px / 2;
    first = false;
  }
  return labels;
}

}  // namespace

double sampleDotRadius(double hex_radius, double metres_per_px) {
  // A fifth of the spacing reads in a close-up; over a whole room the fine grids' dots would be a
  // pixel across, so they get 2.5 px, as far as 0.4 of the spacing keeps them apart.
  const double readable = std::min(2.5 * metres_per_px, 0.4 * hex_radius);
  return std::max(std::clamp(0.2 * hex_radius, 0.01, 0.05), readable);
}

TopView::TopView(Renderer& r, const OccupancyGrid& map, double robot_radius) {
  if (map.width() == 0 || map.height() == 0) return;
  map_mesh_ = r.upload(mapMesh(map, map.inflated(robot_radius)));
  map_extent_ = Eigen::AlignedBox2d(map.origin(), map.origin() + map.size());
}

double TopView::widthShown(const Scenario& s, double aspect) const {
  Eigen::AlignedBox2d shown(Eigen::Vector2d::Zero(), s.world.room_size.head<2>());
  if (map_mesh_) shown.extend(map_extent_);
  const Eigen::Vector2d size = shown.sizes();
  return 1.04 * std::max(size.x(), size.y() * aspect);  // a small margin around the room
}

LabelledImage TopView::render(Renderer& r, SceneMeshes& m, const StepScene& scene,
                              const StepRecord& step, int frame_width, int frame_height,
                              const std::optional<Eigen::AlignedBox2d>& region,
                              Antialiasing antialiasing, int label_font_px) const {
  const Scenario& s = scene.scenario;
  const double aspect = static_cast<double>(frame_width) / frame_height;
  Eigen::AlignedBox2d shown(Eigen::Vector2d::Zero(), s.world.room_size.head<2>());
  if (map_mesh_) shown.extend(map_extent_);
  double width_m = widthShown(s, aspect);
  if (region && !region->isEmpty()) {
    shown = *region;
    width_m = std::max(shown.sizes().x(), shown.sizes().y() * aspect);
  }
  r.beginFrame(RenderCamera::topDown(shown.center(), width_m, aspect), style::kBackground,
               frame_width, frame_height, antialiasing);
  const Eigen::Vector2d half_frame(width_m / 2, width_m / aspect / 2);
  const Eigen::AlignedBox2d frame_W(shown.center() - half_frame, shown.center() + half_frame);
  if (map_mesh_) {
    r.drawMesh(*map_mesh_, Pose3::Identity(), {1.0f, 1.0f, 1.0f, 1.0f}, Eigen::Vector3d::Ones(),
               Shading::Unlit);
  }
  for (const SolidPart& wall : wallParts(s.world)) {
    r.drawMesh(m.unitBox(), wall.box.X_WB, style::kMapOccupied, wall.box.size, Shading::Unlit);
  }
  for (const PlacedObject& placed : scene.constellation.objects) {
    const ObjectType* type = s.findType(placed.type);
    if (type == nullptr) continue;
    const SceneMeshes::Drawable d = m.objectType(*type);
    r.drawMesh(d.mesh, placed.X_WO * d.X_OM, type->color, d.scale);
  }
  const double spacing = gridSpacing(width_m);
  r.drawLines(metreGrid(frame_W, spacing), style::kGridLine, 1.0f);
  drawPredictionDots(r, step);
  drawSurfaceTargets(r, step);
  const FrustumParams& frustum = step.nbv_parameters->frustum;
  drawPairFootprint(r, step.cameras_before.X_WL, step.cameras_before.X_WRc, frustum,
                    style::kCurrentView);
  if (const auto nbv = nbvStereoFrustum(step)) {
    drawPairFootprint(r, nbv->left().pose(), nbv->right().pose(), frustum, style::kNextBestView);
  }
  Vertices path;
  for (std::size_t i = 1; i < step.path_W.size(); ++i) {
    path.insert(path.end(), {{step.path_W[i - 1].x(), step.path_W[i - 1].y(), kLayerPath},
                             {step.path_W[i].x(), step.path_W[i].y(), kLayerPath}});
  }
  r.drawLines(path, style::kPath, 2.5f);
  if (step.nbv) drawIterations(r, *step.nbv, width_m / frame_width);
  drawRobotFootprint(r, step.before, s.robot.radius, style::kCurrentView, 2.0f);
  drawRobotFootprint(r, step.reached, s.robot.radius, style::kNextBestView, 2.0f);
  LabelledImage out{r.endFrame(), {}};
  out.labels = metreGridLabels(out.image, frame_W, spacing, label_font_px);
  return out;
}

}  // namespace asr::sim
