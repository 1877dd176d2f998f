#include "core/world/support_inference.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/world/furniture_geometry.h"

namespace asr {
namespace {

Eigen::AlignedBox2d footprint(const Eigen::AlignedBox3d& b) {
  return Eigen::AlignedBox2d(b.min().head<2>(), b.max().head<2>());
}

// Places: objects whose footprints, grown by half the gap each, overlap (single linkage).
std::vector<std::vector<int>> places(const std::vector<Eigen::AlignedBox3d>& boxes, double gap) {
  const int n = static_cast<int>(boxes.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      Eigen::AlignedBox2d a = footprint(boxes[i]), b = footprint(boxes[j]);
      a.min().array() -= gap / 2, a.max().array() += gap / 2;
      b.min().array() -= gap / 2, b.max().array() += gap / 2;
      if (a.intersects(b)) parent[std::max(root(i), root(j))] = std::min(root(i), root(j));
    }
  }
  std::vector<std::vector<int>> out;
  std::vector<int> index_of(n, -1);
  for (int i = 0; i < n; ++i) {
    const int r = root(i);
    if (index_of[r] < 0) {
      index_of[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[index_of[r]].push_back(i);
  }
  return out;
}

// The heights of a place's levels, lowest first: sorted by base, an object starts a new level
// when its base is above the tops of the current level (it stacks on them).
std::vector<double> levels(const std::vector<Eigen::AlignedBox3d>& boxes,
                           const std::vector<int>& members, double stack_tolerance) {
  std::vector<int> order = members;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return boxes[a].min().z() < boxes[b].min().z(); });
  std::vector<double> out;
  double top = -INFINITY;
  for (const int i : order) {
    if (out.empty() || boxes[i].min().z() >= top - stack_tolerance) {
      out.push_back(boxes[i].min().z());
      top = boxes[i].max().z();
    } else {
      top = std::max(top, boxes[i].max().z());
    }
  }
  return out;
}

// The world axis (+-x, +-y) nearest to `direction`, as a yaw.
double axisYaw(const Eigen::Vector2d& direction) {
  if (direction.norm() < 1e-9) return -M_PI / 2;
  const double yaw = std::atan2(direction.y(), direction.x());
  return std::round(yaw / (M_PI / 2)) * (M_PI / 2);
}

}  // namespace

Eigen::AlignedBox3d worldBox(const Eigen::AlignedBox3d& box_O, const Pose3& X_WO) {
  Eigen::AlignedBox3d out;
  for (int c = 0; c < 8; ++c)
    out.extend(X_WO * box_O.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  return out;
}

std::vector<Furniture> inferSupports(const std::vector<Eigen::AlignedBox3d>& boxes_W,
                                     const SupportInferenceParams& params) {
  const std::vector<std::vector<int>> groups = places(boxes_W, params.place_gap);
  std::vector<Eigen::AlignedBox3d> extents;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& g : groups) {
    Eigen::AlignedBox3d e;
    for (const int i : g) e.extend(boxes_W[i]);
    extents.push_back(e);
    centre += e.center().head<2>() / static_cast<double>(groups.size());
  }
  std::vector<Furniture> out;
  int tables = 0, shelves = 0, blocks = 0, racks = 0;
  for (std::size_t k = 0; k < groups.size(); ++k) {
    std::vector<double> heights = levels(boxes_W, groups[k], params.stack_tolerance);
    heights.erase(std::remove_if(heights.begin(), heights.end(),
                                 [&](double h) { return h < params.floor_height; }),
                  heights.end());
    if (heights.empty()) continue;  // everything stands on the floor
    for (double& h : heights) h -= params.clearance;
    const Eigen::AlignedBox3d& e = extents[k];
    const Eigen::Vector2d reach =
        (e.sizes().head<2>().array() + 2 * params.margin).max(params.min_footprint);
    Furniture f;
    f.X_WF = makePlanarPose(e.center().x(), e.center().y(), 0);
    if (heights.size() == 1) {
      const bool table = heights[0] >= params.table_min_height;
      f.kind = table ? FurnitureKind::Table : FurnitureKind::Box;
      f.name = table ? "table_" + std::to_string(++tables) : "block_" + std::to_string(++blocks);
      f.size = Eigen::Vector3d(reach.x(), reach.y(), heights[0]);
      f.color = table ? Rgba{0.62f, 0.47f, 0.33f, 1.0f} : Rgba{0.55f, 0.55f, 0.55f, 1.0f};
    } else {
      // The back and side panels (2 cm) stand outside the objects' reach.
      const double yaw = axisYaw(centre - e.center().head<2>());
      const bool along_x = std::abs(std::cos(yaw)) > 0.5;
      const Eigen::Vector2d shelf_xy = along_x ? reach : Eigen::Vector2d(reach.y(), reach.x());
      f.kind = FurnitureKind::Shelf;
      f.name = "shelf_" + std::to_string(++shelves);
      f.size = Eigen::Vector3d(shelf_xy.x() + 0.04, shelf_xy.y() + 0.04,
                               e.max().z() + params.shelf_headroom);
      f.shelf_levels = heights;
      f.X_WF = makePlanarPose(e.center().x(), e.center().y(), yaw);
      // the back panel moves out by its thickness, the open side stays at the margin
      f.X_WF.translation().head<2>() -= 0.02 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
      f.color = Rgba{0.8f, 0.8f, 0.78f, 1.0f};
    }
    out.push_back(f);
    if (f.kind != FurnitureKind::Table) continue;
    // Objects held above the table (a dish rack): a rack around the place's objects.
    const double top = heights[0];
    double held_top = -INFINITY;
    for (const int i : groups[k])
      if (boxes_W[i].min().z() > top + params.clearance + params.held_height)
        held_top = std::max(held_top, boxes_W[i].max().z());
    if (!std::isfinite(held_top)) continue;
    Furniture rack;
    rack.kind = FurnitureKind::Rack;
    rack.name = "rack_" + std::to_string(++racks);
    rack.X_WF = makePlanarPose(e.center().x(), e.center().y(), 0, top);
    const double grow = 2 * (params.rack_margin + kRackBar);  // the margin and the bars
    rack.size = Eigen::Vector3d(e.sizes().x() + grow, e.sizes().y() + grow, held_top - top);
    rack.color = Rgba{0.72f, 0.74f, 0.78f, 1.0f};
    out.push_back(rack);
  }
  return out;
}

}  // namespace asr
