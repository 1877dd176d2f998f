#include "core/asr/support_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/world/support_inference.h"

namespace asr {
namespace {

// p_W in the surface's frame (z: height above it).
Eigen::Vector3d inSurface(const SupportSurface& s, const Eigen::Vector3d& p_W) {
  return s.X_WS.inverse() * p_W;
}

bool over(const SupportSurface& s, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = inSurface(s, p_W);
  return std::abs(p.x()) <= s.size.x() / 2 && std::abs(p.y()) <= s.size.y() / 2;
}

// The surface point nearest to p_W, kept `inset` inside the edges where the surface allows.
Eigen::Vector3d nearestOn(const SupportSurface& s, const Eigen::Vector3d& p_W, double inset) {
  const Eigen::Vector3d p = inSurface(s, p_W);
  const double hx = std::max(0.0, s.size.x() / 2 - inset),
               hy = std::max(0.0, s.size.y() / 2 - inset);
  return s.X_WS * Eigen::Vector3d(std::clamp(p.x(), -hx, hx), std::clamp(p.y(), -hy, hy), 0.0);
}

}  // namespace

SupportPlacement placeOnSupport(std::vector<Prediction>& predictions,
                                const std::vector<SupportSurface>& surfaces,
                                const OccupancyGrid& floor, double max_shift, double inset,
                                const PredictionBox& box_of) {
  if (!(max_shift >= 0) || !std::isfinite(max_shift) || !(inset >= 0) || !std::isfinite(inset))
    throw std::invalid_argument("placeOnSupport: max_shift and inset must be finite and >= 0");
  SupportPlacement count;
  std::vector<Prediction> kept;
  kept.reserve(predictions.size());
  for (Prediction& pose : predictions) {
    // The point that stands on a surface: the origin, or a `box` type's lowest point.
    Eigen::Vector3d base = pose.X_WO.translation();
    if (const auto box_O = box_of ? box_of(pose) : std::nullopt) {
      const Eigen::AlignedBox3d b_W = worldBox(*box_O, pose.X_WO);
      base = Eigen::Vector3d(b_W.center().x(), b_W.center().y(), b_W.min().z());
    }
    const Eigen::Vector3d offset = pose.X_WO.translation() - base;
    const SupportSurface* under = nullptr;
    for (const SupportSurface& s : surfaces)
      if (over(s, base) &&
          (!under || std::abs(inSurface(s, base).z()) < std::abs(inSurface(*under, base).z())))
        under = &s;
    if (under) {
      const Eigen::Vector3d onto = nearestOn(*under, base, 0.0);
      if ((onto - base).norm() > 1e-9) ++count.lifted;
      pose.X_WO.translation() = Eigen::Vector3d(base.x(), base.y(), onto.z()) + offset;
      kept.push_back(pose);
      continue;
    }
    if (floor.stateAt(base.head<2>()) != CellState::Free) {
      if (floor.cellOf(base.head<2>())) {
        kept.push_back(pose);  // over something core has no surface for
      } else {
        ++count.dropped;  // outside the map
      }
      continue;
    }
    std::optional<Eigen::Vector3d> best;
    double best_d = std::numeric_limits<double>::infinity();
    for (const SupportSurface& s : surfaces) {
      const Eigen::Vector3d q = nearestOn(s, base, inset);
      const double d = (q - base).norm();
      if ((q - base).head<2>().norm() <= max_shift && d < best_d) best = q, best_d = d;
    }
    if (!best) {
      ++count.dropped;
      continue;
    }
    ++count.shifted;
    pose.X_WO.translation() = *best + offset;
    kept.push_back(pose);
  }
  predictions = std::move(kept);
  return count;
}

}  // namespace asr
