#include "core/asr/uninformed_tour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/asr/support_surfaces.h"
#include "core/geometry/angles.h"
#include "core/geometry/geodesic_sphere.h"
#include "core/geometry/segment_box.h"
#include "core/geometry/stereo_frustum.h"
#include "core/robot/kinematics.h"
#include "core/scenario/furniture_geometry.h"

namespace asr {
namespace {

// Grid centres over the room that are free and connected to the start on `inflated`.
std::vector<Eigen::Vector2d> candidatePositions(const World& world, const OccupancyGrid& inflated,
                                                const Eigen::Vector2d& start_W, double spacing) {
  const std::vector<bool> reachable = reachableCells(inflated, start_W);
  std::vector<Eigen::Vector2d> out;
  const int nx = static_cast<int>(std::floor(world.room_size.x() / spacing));
  const int ny = static_cast<int>(std::floor(world.room_size.y() / spacing));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector2d p((i + 0.5) * spacing, (j + 0.5) * spacing);
      const auto cell = inflated.cellOf(p);
      if (cell && reachable[static_cast<std::size_t>(cell->y()) * inflated.width() + cell->x()])
        out.push_back(p);
    }
  return out;
}

// The side of a sample the camera at eye_W looks from: the quadrant of its direction in the
// surface's frame (0: +x, 1: +y, 2: -x, 3: -y).
int sideOf(const Eigen::Vector3d& sample_W, double surface_yaw, const Eigen::Vector3d& eye_W) {
  const Eigen::Vector3d d = eye_W - sample_W;
  const double a = wrapToTwoPi(std::atan2(d.y(), d.x()) - surface_yaw + M_PI / 4);
  return std::min(3, static_cast<int>(a / (M_PI / 2)));
}

// Both cameras' inward half-spaces of one view.
std::array<Eigen::Vector4d, 12> viewPlanes(const Robot& robot, const RobotConfiguration& c) {
  const auto [X_WL, X_WR] =
      stereoCameraPoses(cameraPoses(robot.mount, c).X_WP, robot.mount.stereo_baseline);
  const auto l = Frustum(X_WL, robot.frustum).planes(), r = Frustum(X_WR, robot.frustum).planes();
  std::array<Eigen::Vector4d, 12> out;
  std::copy(l.begin(), l.end(), out.begin());
  std::copy(r.begin(), r.end(), out.begin() + 6);
  return out;
}

// Whether the ball of `radius` around p lies in both frustums.
bool ballInside(const std::array<Eigen::Vector4d, 12>& planes, const Eigen::Vector3d& p,
                double radius) {
  return std::all_of(planes.begin(), planes.end(), [&](const Eigen::Vector4d& h) {
    return h.head<3>().dot(p) + h.w() >= radius;
  });
}

// The planes of a view with the base at the origin, moved to world position (x, y): a half-space
// n . p + d >= 0 moved by t keeps n and becomes d - n . t. Computing the planes once per heading
// and view, not once per candidate position, is what makes the tour fast enough for batches of
// runs (docs/benchmarks.md).
std::array<Eigen::Vector4d, 12> movedPlanes(const std::array<Eigen::Vector4d, 12>& at_origin,
                                            const Eigen::Vector2d& position) {
  std::array<Eigen::Vector4d, 12> out = at_origin;
  for (Eigen::Vector4d& h : out) h.w() -= h.head<2>().dot(position);
  return out;
}

// The targets (sample, side) some view of (position, heading) sees, and those views (in the
// given order). `view_planes` holds each view's planes for the heading with the base at the
// origin; `visible` lists the samples within reach and in line of sight of the position, `sides`
// the side each is seen from.
struct Coverage {
  std::vector<int> targets;
  std::vector<PanTilt> views;
};
Coverage coverageOf(const Eigen::Vector2d& position, const std::vector<PanTilt>& views,
                    const std::vector<std::array<Eigen::Vector4d, 12>>& view_planes,
                    const std::vector<Eigen::Vector3d>& samples, const std::vector<int>& visible,
                    const std::vector<int>& sides, double object_radius) {
  Coverage out;
  std::vector<bool> seen(visible.size(), false);
  for (std::size_t v = 0; v < views.size(); ++v) {
    const auto planes = movedPlanes(view_planes[v], position);
    bool useful = false;
    for (std::size_t k = 0; k < visible.size(); ++k) {
      if (!ballInside(planes, samples[visible[k]], object_radius)) continue;
      seen[k] = true;
      useful = true;
    }
    if (useful) out.views.push_back(views[v]);
  }
  for (std::size_t k = 0; k < visible.size(); ++k)
    if (seen[k]) out.targets.push_back(visible[k] * 4 + sides[k]);
  return out;
}

// The camera pivot at `position` (tilt 0): where the tour planner looks from.
Eigen::Vector3d eyeAt(const Robot& robot, const Eigen::Vector2d& position) {
  return cameraPoses(robot.mount, {position.x(), position.y(), 0, 0, 0}).X_WP.translation();
}

// Samples within the far clipping distance of the eye that no solid part hides from it.
std::vector<int> visibleSamples(const Robot& robot, const Eigen::Vector3d& eye,
                                const std::vector<Eigen::Vector3d>& samples,
                                const std::vector<SolidPart>& solids) {
  std::vector<int> out;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if ((samples[i] - eye).norm() > robot.frustum.fcp) continue;
    const bool hidden = std::any_of(solids.begin(), solids.end(), [&](const SolidPart& s) {
      return segmentIntersectsBox(eye, samples[i], s.box);
    });
    if (!hidden) out.push_back(static_cast<int>(i));
  }
  return out;
}

struct Candidate {
  Eigen::Vector2d position;
  double heading = 0;
  Coverage coverage;  // targets sample * 4 + side, ascending, and the views that see them
};

// Greedy set cover over the candidates while one adds at least `min_gain` targets; returns the
// chosen ones in choice order and the targets they cover.
std::vector<TourStop> chooseStops(const std::vector<Candidate>& candidates, int target_count,
                                  int min_gain, std::vector<bool>& covered) {
  covered.assign(static_cast<std::size_t>(target_count), false);
  std::vector<TourStop> stops;
  for (;;) {
    int best = -1, best_gain = min_gain - 1;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      int gain = 0;
      for (int t : candidates[i].coverage.targets) gain += covered[t] ? 0 : 1;
      if (gain > best_gain) best_gain = gain, best = static_cast<int>(i);
    }
    if (best < 0) return stops;
    const Candidate& c = candidates[best];
    for (int t : c.coverage.targets) covered[t] = true;
    stops.push_back({c.position.x(), c.position.y(), c.heading, c.coverage.views, best_gain});
  }
}

std::vector<TourStop> nearestNeighbourOrder(std::vector<TourStop> stops, Eigen::Vector2d from) {
  std::vector<TourStop> out;
  while (!stops.empty()) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < stops.size(); ++i)
      if ((Eigen::Vector2d(stops[i].x, stops[i].y) - from).norm() <
          (Eigen::Vector2d(stops[best].x, stops[best].y) - from).norm())
        best = i;
    from = {stops[best].x, stops[best].y};
    out.push_back(stops[best]);
    stops.erase(stops.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return out;
}

}  // namespace

ParameterErrors UninformedSearchParams::validate() const {
  ParameterCheck c;
  c.positive("grid_spacing", grid_spacing);
  c.nonNegative("clearance", clearance);
  c.positive("heading_step", heading_step);
  if (view_spacing) c.positive("view_spacing", *view_spacing);
  c.positive("surface_sample_spacing", surface_sample_spacing);
  c.nonNegative("sample_height", sample_height);
  c.nonNegative("object_radius", object_radius);
  c.positiveCount("min_new_targets", min_new_targets);
  c.positiveCount("max_views", max_views);
  return std::move(c).errors();
}

std::vector<PanTilt> tessellatedViews(const PanTiltUnit& ptu, double spacing) {
  std::vector<PanTilt> left;
  for (const Eigen::Vector3d& d : geodesicSphere(geodesicFrequencyFor(spacing))) {
    const PanTilt v{std::atan2(d.y(), d.x()), std::asin(std::clamp(d.z(), -1.0, 1.0))};
    if (v.pan >= ptu.pan_min && v.pan <= ptu.pan_max && v.tilt >= ptu.tilt_min &&
        v.tilt <= ptu.tilt_max)
      left.push_back(v);
  }
  std::sort(left.begin(), left.end(), [](const PanTilt& a, const PanTilt& b) {
    return a.pan != b.pan ? a.pan < b.pan : a.tilt < b.tilt;
  });
  std::vector<PanTilt> chain;
  while (!left.empty()) {
    std::size_t next = 0;
    if (!chain.empty()) {
      const auto dist = [&](const PanTilt& v) {
        return std::hypot(v.pan - chain.back().pan, v.tilt - chain.back().tilt);
      };
      for (std::size_t i = 1; i < left.size(); ++i)
        if (dist(left[i]) < dist(left[next])) next = i;
    }
    chain.push_back(left[next]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(next));
  }
  return chain;
}

UninformedTour planUninformedTour(const Scenario& scenario, const OccupancyGrid& floor,
                                  const Eigen::Vector2d& start_W,
                                  const UninformedSearchParams& params) {
  throwIfInvalid(params.validate(), "uninformed search");
  const Robot& robot = scenario.robot;
  UninformedTour tour;
  const std::vector<PanTilt> views = tessellatedViews(
      robot.ptu,
      params.view_spacing.value_or(std::min(robot.frustum.fovx, robot.frustum.fovy) / 2));
  tour.sphere_views = static_cast<int>(views.size());

  std::vector<Eigen::Vector3d> samples;
  std::vector<double> surface_yaw;  // per sample
  for (const SupportSurface& s : supportSurfaces(scenario.world)) {
    const auto more = surfaceSamples(s, params.surface_sample_spacing, params.sample_height);
    samples.insert(samples.end(), more.begin(), more.end());
    const Eigen::Vector3d x_W = s.X_WS.linear().col(0);
    surface_yaw.insert(surface_yaw.end(), more.size(), std::atan2(x_W.y(), x_W.x()));
  }
  tour.surface_samples = static_cast<int>(samples.size());

  const OccupancyGrid inflated = floor.inflated(robot.radius + params.clearance);
  const auto positions = candidatePositions(scenario.world, inflated, start_W, params.grid_spacing);
  tour.candidates = static_cast<int>(positions.size());
  const std::vector<SolidPart> solids = staticSolidParts(scenario.world);
  const int headings = std::max(1, static_cast<int>(std::lround(2 * M_PI / params.heading_step)));

  // view_planes[k][v]: view v at heading k with the base at the origin.
  std::vector<std::vector<std::array<Eigen::Vector4d, 12>>> view_planes(headings);
  for (int k = 0; k < headings; ++k)
    for (const PanTilt& v : views)
      view_planes[k].push_back(
          viewPlanes(robot, {0.0, 0.0, wrapToPi(k * 2 * M_PI / headings), v.pan, v.tilt}));

  std::vector<Candidate> candidates;
  for (const Eigen::Vector2d& p : positions) {
    const Eigen::Vector3d eye = eyeAt(robot, p);
    const std::vector<int> visible = visibleSamples(robot, eye, samples, solids);
    if (visible.empty()) continue;
    std::vector<int> sides;
    for (int i : visible) sides.push_back(sideOf(samples[i], surface_yaw[i], eye));
    for (int k = 0; k < headings; ++k) {
      const double heading = wrapToPi(k * 2 * M_PI / headings);
      Coverage c =
          coverageOf(p, views, view_planes[k], samples, visible, sides, params.object_radius);
      if (!c.targets.empty()) candidates.push_back({p, heading, std::move(c)});
    }
  }
  std::vector<bool> covered;
  tour.stops = nearestNeighbourOrder(
      chooseStops(candidates, 4 * tour.surface_samples, params.min_new_targets, covered), start_W);
  for (int i = 0; i < tour.surface_samples; ++i) {
    const int sides = static_cast<int>(covered[4 * i]) + covered[4 * i + 1] + covered[4 * i + 2] +
                      covered[4 * i + 3];
    tour.covered_samples += sides > 0;
    tour.covered_targets += sides;
  }
  return tour;
}

}  // namespace asr
