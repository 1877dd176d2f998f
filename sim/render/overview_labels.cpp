#include "sim/render/overview_labels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "core/geometry/oriented_box.h"
#include "sim/render/overview.h"
#include "sim/render/printf_format.h"

namespace asr::sim {
namespace {

constexpr double kMarkOutside = 0.05;   // m, metre marks beyond the walls' outer faces
constexpr double kObjectLabelGap = 16;  // px at least from an object's centre to its label
constexpr int kObjectClearPad = 3;      // px kept clear around an object's picture
constexpr double kLeaderMinLength = 3;  // px; a label nearer its point needs no leader

// "x 0 m", "1", "2", ...: one mark per metre from 0 to `length`, at `at(v)`.
template <class At>
void addMetreMarks(std::vector<WorldLabel>& out, const char* axis, double length, At at) {
  for (int v = 0; v <= static_cast<int>(std::floor(length + 1e-9)); ++v) {
    out.push_back({LabelKind::Metre, v == 0 ? textf("%s 0 m", axis) : textf("%d", v), at(v), {}});
  }
}

TextPanelStyle styleOf(LabelKind kind, int height) {
  switch (kind) {
    case LabelKind::Title:
    case LabelKind::Legend:
      return lightLabelStyle(captionFontPx(height));
    case LabelKind::Furniture:
      return lightLabelStyle(std::max(8, height / 50));
    case LabelKind::Object:
    case LabelKind::Metre:
      break;
  }
  return lightLabelStyle(markLabelFontPx(height));
}

constexpr int kCornerMargin = 8;  // px between a corner panel and the picture's edges

PixelRect cornerRect(PanelCorner corner, const PanelSize& size, int width, int height) {
  const bool right = corner == PanelCorner::TopRight || corner == PanelCorner::BottomRight;
  const bool bottom = corner == PanelCorner::BottomLeft || corner == PanelCorner::BottomRight;
  return {right ? std::max(0, width - kCornerMargin - size.width) : kCornerMargin,
          bottom ? std::max(0, height - kCornerMargin - size.height) : kCornerMargin, size.width,
          size.height};
}

// Pixels of `rect` in which something is drawn: not the white background.
long drawnPixels(const Image& image, const PixelRect& rect) {
  long n = 0;
  for (int y = std::max(0, rect.y); y < std::min(image.height, rect.y + rect.height); ++y) {
    for (int x = std::max(0, rect.x); x < std::min(image.width, rect.x + rect.width); ++x) {
      const Rgba8 p = image.at(x, y);
      n += std::min({p.r, p.g, p.b}) < 250 ? 1 : 0;
    }
  }
  return n;
}

std::optional<Eigen::Vector2d> insidePixel(const RenderCamera& camera, const Eigen::Vector3d& p_W,
                                           int width, int height) {
  const auto px = camera.pixelOf(p_W, width, height);
  if (!px || px->x() < 0 || px->y() < 0 || px->x() > width || px->y() > height) {
    return std::nullopt;
  }
  return px;
}

// The pixels a world box covers in the picture, grown by kObjectClearPad; empty when part of the
// box lies behind the camera.
std::optional<PixelRect> pictureOf(const Eigen::AlignedBox3d& box_W, const RenderCamera& camera,
                                   int width, int height) {
  std::vector<Eigen::Vector2d> corners;
  for (int i = 0; i < 8; ++i) {
    const auto px = camera.pixelOf(box_W.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)),
                                   width, height);
    if (!px) return std::nullopt;
    corners.push_back(*px);
  }
  return PixelRect::around(corners, kObjectClearPad);
}

}  // namespace

std::vector<WorldLabel> overviewWorldLabels(const Scenario& s, const Constellation& c,
                                            SceneMeshes& meshes,
                                            const Eigen::Vector3d& view_direction_W) {
  std::vector<WorldLabel> out;
  for (const Furniture& f : s.world.furniture) {
    const Eigen::AlignedBox3d b = furnitureBounds(f, meshes);
    out.push_back(
        {LabelKind::Furniture, f.name, {b.center().x(), b.center().y(), b.max().z()}, {}});
  }
  for (const PlacedObject& o : c.objects) {
    const ObjectType* type = s.findType(o.type);
    if (type == nullptr) continue;  // loadScenario rejects unknown types
    const Eigen::AlignedBox3d b_O = meshes.objectType(*type).bounds_O;
    const OrientedBox box{o.X_WO * Eigen::Translation3d(b_O.center()), b_O.sizes()};
    out.push_back({LabelKind::Object, type->name, box.X_WB.translation(), box.worldBounds()});
  }
  // The marks go along the two floor edges nearest the camera, in front of the room's contents.
  const Eigen::Vector3d room = s.world.room_size;
  const double out_by = (s.world.boundary_walls ? s.world.wall_thickness : 0.0) + kMarkOutside;
  const double y_edge = view_direction_W.y() >= 0 ? -out_by : room.y() + out_by;
  const double x_edge = view_direction_W.x() >= 0 ? -out_by : room.x() + out_by;
  addMetreMarks(out, "x", room.x(), [&](int x) { return Eigen::Vector3d(x, y_edge, 0); });
  addMetreMarks(out, "y", room.y(), [&](int y) { return Eigen::Vector3d(x_edge, y, 0); });
  return out;
}

std::vector<PlacedLabel> layoutOverviewLabels(const std::vector<TextLine>& title,
                                              const std::vector<TextLine>& legend,
                                              const std::vector<WorldLabel>& labels,
                                              const RenderCamera& camera, const Image& scene) {
  const int width = scene.width, height = scene.height;
  LabelLayout layout(width, height);
  std::vector<PlacedLabel> out;
  using Corners = std::array<PanelCorner, 4>;
  for (const auto& [kind, lines, preferred] :
       {std::tuple{LabelKind::Title, &title,
                   Corners{PanelCorner::TopLeft, PanelCorner::TopRight, PanelCorner::BottomLeft,
                           PanelCorner::BottomRight}},
        std::tuple{LabelKind::Legend, &legend,
                   Corners{PanelCorner::TopRight, PanelCorner::TopLeft, PanelCorner::BottomRight,
                           PanelCorner::BottomLeft}}}) {
    if (lines->empty()) continue;
    const TextPanelStyle style = styleOf(kind, height);
    const PanelSize size = measureTextPanel(*lines, style);
    std::optional<PixelRect> best;
    long best_cover = 0;
    for (const PanelCorner corner : preferred) {
      const PixelRect box = cornerRect(corner, size, width, height);
      const long cover = drawnPixels(scene, box);
      if (layout.overlapsTaken(box) || (best && cover >= best_cover)) continue;
      best = box;
      best_cover = cover;
    }
    // Every corner taken (a picture too narrow for title and legend side by side): the first
    // preferred corner all the same, over what is there, rather than no title.
    if (!best) best = cornerRect(preferred.front(), size, width, height);
    layout.keepClear(*best);
    out.push_back({kind, *lines, style, *best, std::nullopt});
  }
  for (const WorldLabel& l : labels) {
    if (l.keep_clear_W.isEmpty()) continue;
    if (const auto r = pictureOf(l.keep_clear_W, camera, width, height)) layout.keepClear(*r);
  }
  for (const LabelKind kind : {LabelKind::Metre, LabelKind::Furniture, LabelKind::Object}) {
    const TextPanelStyle style = styleOf(kind, height);
    for (const WorldLabel& l : labels) {
      if (l.kind != kind) continue;
      const auto anchor = insidePixel(camera, l.anchor_W, width, height);
      if (!anchor) continue;
      const std::vector<TextLine> lines{TextLine(l.text)};
      const PixelRect box = layout.place(*anchor, measureTextPanel(lines, style),
                                         kind == LabelKind::Object ? kObjectLabelGap : 0.0);
      const bool far = (box.nearestPoint(*anchor) - *anchor).norm() > kLeaderMinLength;
      out.push_back({kind, lines, style, box, far ? anchor : std::nullopt});
    }
  }
  return out;
}

void drawLabels(VectorCanvas& canvas, const std::vector<PlacedLabel>& labels) {
  // Continuous pixel coordinates, pixel (i, j) covering [i, i + 1) x [j, j + 1): pixelOf's and
  // cairo's convention alike.
  const CanvasColour ink{double(kLabelInk.r), double(kLabelInk.g), double(kLabelInk.b), 255};
  for (const PlacedLabel& l : labels) {
    if (!l.leader_to_px) continue;
    const Eigen::Vector2d from = l.box.nearestPoint(*l.leader_to_px);
    canvas.line({from.x(), from.y()}, {l.leader_to_px->x(), l.leader_to_px->y()}, ink, 1.0);
    canvas.disc({l.leader_to_px->x(), l.leader_to_px->y()}, 2.0, ink);
  }
  for (const PlacedLabel& l : labels) drawTextPanelAt(canvas, l.lines, l.box.x, l.box.y, l.style);
}

}  // namespace asr::sim
