#include "sim/render/label_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace asr::sim {
namespace {

// How far past the minimum distance each ring of candidates lies, px: close rings first, so a
// label stays near what it names when it can.
constexpr double kRings[] = {0, 14, 32, 56, 88, 130, 185, 260, 360};
constexpr int kDirections = 16;

}  // namespace

long PixelRect::overlapArea(const PixelRect& o, int gap) const {
  const long w = std::min(x + width + gap, o.x + o.width) - std::max(x - gap, o.x);
  const long h = std::min(y + height + gap, o.y + o.height) - std::max(y - gap, o.y);
  return w > 0 && h > 0 ? w * h : 0;
}

bool PixelRect::insideImage(int image_width, int image_height) const {
  return x >= 0 && y >= 0 && x + width <= image_width && y + height <= image_height;
}

Eigen::Vector2d PixelRect::nearestPoint(const Eigen::Vector2d& p) const {
  return {std::clamp(p.x(), double(x), double(x + width)),
          std::clamp(p.y(), double(y), double(y + height))};
}

PixelRect PixelRect::around(const std::vector<Eigen::Vector2d>& points, int pad) {
  if (points.empty()) return {};
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const Eigen::Vector2d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const int x0 = static_cast<int>(std::floor(lo.x())) - pad;
  const int y0 = static_cast<int>(std::floor(lo.y())) - pad;
  return {x0, y0, static_cast<int>(std::ceil(hi.x())) + pad - x0,
          static_cast<int>(std::ceil(hi.y())) + pad - y0};
}

LabelLayout::LabelLayout(int width, int height, int gap_px)
    : width_(width), height_(height), gap_(gap_px) {}

void LabelLayout::keepClear(const PixelRect& rect) { taken_.push_back(rect); }

long LabelLayout::overlapWithTaken(const PixelRect& rect) const {
  long area = 0;
  for (const PixelRect& t : taken_) area += rect.overlapArea(t, gap_);
  return area;
}

PixelRect LabelLayout::place(const Eigen::Vector2d& anchor_px, const PanelSize& size,
                             double min_distance_px) {
  const Eigen::Vector2d half(size.width / 2.0, size.height / 2.0);
  PixelRect best;
  long best_overlap = std::numeric_limits<long>::max();
  // Tries the label centred at `centre`, moved inside the picture; true when it is free.
  const auto tryCentre = [&](const Eigen::Vector2d& centre) {
    PixelRect r{static_cast<int>(std::lround(centre.x() - half.x())),
                static_cast<int>(std::lround(centre.y() - half.y())), size.width, size.height};
    r.x = std::clamp(r.x, 0, std::max(0, width_ - r.width));
    r.y = std::clamp(r.y, 0, std::max(0, height_ - r.height));
    const long overlap = overlapWithTaken(r);
    if (overlap < best_overlap) {
      best = r;
      best_overlap = overlap;
    }
    return overlap == 0;
  };
  bool found = min_distance_px <= 0 && tryCentre(anchor_px);
  for (const double ring : kRings) {
    const double r = min_distance_px + ring;
    if (found) break;
    if (r <= 0) continue;
    for (int k = 0; k < kDirections && !found; ++k) {
      // Straight up first, then alternately to either side of it: 0, +1, -1, +2, ... steps.
      const int j = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
      const double a = -std::numbers::pi / 2 + j * 2 * std::numbers::pi / kDirections;
      const Eigen::Vector2d dir(std::cos(a), std::sin(a));
      // The label's near side about r from the anchor: its centre half its size farther out.
      found = tryCentre(anchor_px + r * dir + dir.cwiseProduct(half));
    }
  }
  taken_.push_back(best);
  return best;
}

}  // namespace asr::sim
