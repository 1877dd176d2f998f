#include "core/asr/surface_coverage.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angles.h"
#include "core/geometry/geodesic_sphere.h"
#include "core/geometry/segment_box.h"
#include "core/geometry/stereo_frustum.h"
#include "core/world/support_surfaces.h"

namespace asr {
namespace {

using ViewPlanes = std::array<Eigen::Vector4d, 12>;  // both cameras' inward half-spaces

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

ViewPlanes planesOf(const Pose3& X_WL, const Pose3& X_WR, const FrustumParams& frustum) {
  const auto l = Frustum(X_WL, frustum).planes(), r = Frustum(X_WR, frustum).planes();
  ViewPlanes out;
  std::copy(l.begin(), l.end(), out.begin());
  std::copy(r.begin(), r.end(), out.begin() + 6);
  return out;
}

// Whether the ball of `radius` around p lies in both frustums.
bool ballInside(const ViewPlanes& planes, const Eigen::Vector3d& p, double radius) {
  return std::all_of(planes.begin(), planes.end(), [&](const Eigen::Vector4d& h) {
    return h.head<3>().dot(p) + h.w() >= radius;
  });
}

// The planes of a view with the base at the origin, moved to world position (x, y): a half-space
// n . p + d >= 0 moved by t keeps n and becomes d - n . t. Computing the planes once per heading
// and view, not once per candidate position, is what makes the tour fast enough for batches of
// runs (docs/benchmarks.md).
ViewPlanes movedPlanes(const ViewPlanes& at_origin, const Eigen::Vector2d& position) {
  ViewPlanes out = at_origin;
  for (Eigen::Vector4d& h : out) h.w() -= h.head<2>().dot(position);
  return out;
}

// The camera pivot at `position` (tilt 0): where candidates look from.
Eigen::Vector3d eyeAt(const Robot& robot, const Eigen::Vector2d& position) {
  return cameraPoses(robot.mount, {position.x(), position.y(), 0, 0, 0}).X_WP.translation();
}

bool hidden(const SurfaceTargets& targets, const Eigen::Vector3d& eye, int sample) {
  return std::any_of(targets.solids.begin(), targets.solids.end(), [&](const SolidPart& s) {
    return segmentIntersectsBox(eye, targets.samples_W[sample], s.box);
  });
}

// Samples within `reach` of the eye that no solid part hides from it.
std::vector<int> visibleSamples(const SurfaceTargets& targets, const Eigen::Vector3d& eye,
                                double reach) {
  std::vector<int> out;
  for (std::size_t i = 0; i < targets.samples_W.size(); ++i) {
    const int s = static_cast<int>(i);
    if ((targets.samples_W[i] - eye).norm() <= reach && !hidden(targets, eye, s)) out.push_back(s);
  }
  return out;
}

}  // namespace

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

SurfaceTargets surfaceTargets(const World& world, const UninformedSearchParams& params) {
  throwIfInvalid(params.validate(), "uninformed search");
  SurfaceTargets out;
  for (const SupportSurface& s : supportSurfaces(world)) {
    const auto more = surfaceSamples(s, params.surface_sample_spacing, params.sample_height);
    out.samples_W.insert(out.samples_W.end(), more.begin(), more.end());
    const Eigen::Vector3d x_W = s.X_WS.linear().col(0);
    out.surface_yaw.insert(out.surface_yaw.end(), more.size(), std::atan2(x_W.y(), x_W.x()));
  }
  out.solids = staticSolidParts(world);
  out.object_radius = params.object_radius;
  return out;
}

std::vector<int> targetsSeenBy(const SurfaceTargets& targets, const CameraPoses& cameras,
                               const FrustumParams& frustum) {
  const ViewPlanes planes = planesOf(cameras.X_WL, cameras.X_WRc, frustum);
  const Eigen::Vector3d eye = cameras.X_WP.translation();
  std::vector<int> out;
  for (std::size_t i = 0; i < targets.samples_W.size(); ++i) {
    const int s = static_cast<int>(i);
    if (!ballInside(planes, targets.samples_W[i], targets.object_radius) || hidden(targets, eye, s))
      continue;
    out.push_back(4 * s + sideOf(targets.samples_W[i], targets.surface_yaw[i], eye));
  }
  return out;
}

std::optional<double> seenSampleFraction(const SurfaceTargets& targets,
                                         const std::vector<CameraPoses>& views,
                                         const FrustumParams& frustum) {
  if (targets.samples_W.empty()) return std::nullopt;
  std::vector<bool> seen(targets.samples_W.size(), false);
  for (const CameraPoses& v : views)
    for (int t : targetsSeenBy(targets, v, frustum)) seen[t / 4] = true;
  return static_cast<double>(std::count(seen.begin(), seen.end(), true)) /
         static_cast<double>(seen.size());
}

CandidateViews candidateViews(const KnownWorld& world, const OccupancyGrid& floor,
                              const Eigen::Vector2d& start_W, const SurfaceTargets& targets,
                              const UninformedSearchParams& params) {
  throwIfInvalid(params.validate(), "uninformed search");
  const Robot& robot = world.robot;
  CandidateViews out;
  const std::vector<PanTilt> views = tessellatedViews(
      robot.ptu,
      params.view_spacing.value_or(std::min(robot.frustum.fovx, robot.frustum.fovy) / 2));
  out.sphere_views = static_cast<int>(views.size());

  const OccupancyGrid inflated = floor.inflated(robot.radius + params.clearance);
  const auto positions = candidatePositions(world.world, inflated, start_W, params.grid_spacing);
  out.positions = static_cast<int>(positions.size());
  const int headings = std::max(1, static_cast<int>(std::lround(2 * M_PI / params.heading_step)));

  // view_planes[k][v]: view v at heading k with the base at the origin.
  std::vector<std::vector<ViewPlanes>> view_planes(headings);
  for (int k = 0; k < headings; ++k)
    for (const PanTilt& v : views) {
      const CameraPoses c =
          cameraPoses(robot.mount, {0.0, 0.0, wrapToPi(k * 2 * M_PI / headings), v.pan, v.tilt});
      const auto [X_WL, X_WR] = stereoCameraPoses(c.X_WP, robot.mount.stereo_baseline);
      view_planes[k].push_back(planesOf(X_WL, X_WR, robot.frustum));
    }

  for (const Eigen::Vector2d& p : positions) {
    const Eigen::Vector3d eye = eyeAt(robot, p);
    const std::vector<int> visible = visibleSamples(targets, eye, robot.frustum.fcp);
    if (visible.empty()) continue;
    std::vector<int> sides;
    for (int i : visible)
      sides.push_back(sideOf(targets.samples_W[i], targets.surface_yaw[i], eye));
    for (int k = 0; k < headings; ++k) {
      const double heading = wrapToPi(k * 2 * M_PI / headings);
      for (std::size_t v = 0; v < views.size(); ++v) {
        const ViewPlanes planes = movedPlanes(view_planes[k][v], p);
        CandidateView c{p, heading, views[v], {}};
        for (std::size_t j = 0; j < visible.size(); ++j)
          if (ballInside(planes, targets.samples_W[visible[j]], targets.object_radius))
            c.targets.push_back(4 * visible[j] + sides[j]);
        if (!c.targets.empty()) out.views.push_back(std::move(c));
      }
    }
  }
  return out;
}

}  // namespace asr
