#include "sim/detection/object_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/geometry/frustum.h"

namespace asr::sim {
namespace {

// Test points are pulled this far towards the centre, so that a ray ends inside the object's
// hull rather than exactly on (or just outside) its surface.
constexpr double kInset = 0.9;

// `count` points spread over `candidates` by farthest-point sampling, after the centre.
std::vector<Eigen::Vector3d> spreadSamples(const std::vector<Eigen::Vector3d>& candidates,
                                           const Eigen::Vector3d& centre, int count) {
  std::vector<Eigen::Vector3d> out{centre};
  std::vector<double> nearest(candidates.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < candidates.size(); ++i) nearest[i] = (candidates[i] - centre).norm();
  while (static_cast<int>(out.size()) < count) {
    const auto best = std::max_element(nearest.begin(), nearest.end());
    if (best == nearest.end() || *best <= 1e-6) break;  // no distinct candidate left
    const Eigen::Vector3d p = candidates[best - nearest.begin()];
    out.push_back(centre + kInset * (p - centre));
    for (std::size_t i = 0; i < candidates.size(); ++i)
      nearest[i] = std::min(nearest[i], (candidates[i] - p).norm());
  }
  return out;
}

DetectableObject describe(const PlacedObject& placed, const ObjectType& type, MeshLibrary& meshes,
                          int sample_count) {
  DetectableObject o;
  o.placed = &placed;
  o.type = &type;
  o.owner = placed.type + "/" + placed.id;
  Eigen::Vector3d lo, hi;
  std::vector<Eigen::Vector3d> candidates;
  if (!type.mesh_path.empty()) {
    const TriangleMesh& mesh = meshes.get(type.mesh_path);
    lo = mesh.minCorner().cast<double>();
    hi = mesh.maxCorner().cast<double>();
    for (const auto& p : mesh.positions) candidates.push_back(p.cast<double>());
  } else {  // the type's box: `size` standing on the origin, or `box` as given
    lo = type.boxO().min();
    hi = type.boxO().max();
  }
  for (int i = 0; i < 8; ++i)
    o.corners_O[i] = Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                     (i & 4) ? hi.z() : lo.z());
  if (candidates.empty()) candidates.assign(o.corners_O.begin(), o.corners_O.end());
  o.centre_O = (lo + hi) / 2;
  o.samples_O = spreadSamples(candidates, o.centre_O, sample_count);
  return o;
}

}  // namespace

const char* toString(Visibility v) {
  switch (v) {
    case Visibility::Visible:
      return "visible";
    case Visibility::OutsideFrustum:
      return "outside the frustum";
    case Visibility::TooNear:
      return "nearer than ncp";
    case Visibility::TooFar:
      return "farther than fcp";
    case Visibility::Unfavourable:
      return "seen from an unfavourable side";
    case Visibility::Occluded:
      return "occluded";
  }
  return "?";
}

ObjectDetector::ObjectDetector(const Scenario& scenario, const Constellation& constellation,
                               const CollisionWorld& world, MeshLibrary& meshes)
    : world_(world), frustum_(scenario.robot.frustum), params_(scenario.simulation.detection) {
  validate(frustum_);
  if (params_.occlusion_points < 1)
    throw std::invalid_argument("detection: occlusion_points must be >= 1");
  if (!(params_.min_visible_fraction >= 0 && params_.min_visible_fraction <= 1))
    throw std::invalid_argument("detection: min_visible_fraction must be in [0, 1]");
  for (const auto& placed : constellation.objects) {
    const ObjectType* type = scenario.findType(placed.type);
    if (type == nullptr) throw std::invalid_argument("unknown object type '" + placed.type + "'");
    objects_.push_back(describe(placed, *type, meshes, params_.occlusion_points));
    objects_.back().body = world.objectIndex(objects_.back().owner);
  }
  if (!scenario.world.objects_may_overlap) return;
  for (const Penetration& p : world.objectPenetrations(0.0)) {
    const int a = world.objectIndex(p.a), b = world.objectIndex(p.b);
    if (a < 0 || b < 0) continue;  // furniture, walls, the floor
    for (DetectableObject& o : objects_) {
      if (o.body == a) o.overlapping.push_back(b);
      if (o.body == b) o.overlapping.push_back(a);
    }
  }
}

Visibility ObjectDetector::frustumTest(const Pose3& X_WC, const Pose3& X_WO,
                                       const DetectableObject& o) const {
  const Frustum frustum(X_WC, frustum_);
  const Pose3 X_CW = X_WC.inverse();
  bool near = false, far = false, aside = false;
  int inside = 0;
  for (const auto& c_O : o.corners_O) {
    const Eigen::Vector3d c_W = X_WO * c_O;
    if (frustum.contains(c_W)) {
      ++inside;
      continue;
    }
    const double depth = (X_CW * c_W).x();
    near = near || depth < frustum_.ncp;
    far = far || depth > frustum_.fcp;
    aside = true;
  }
  // Partial visibility: enough corners inside is seen (min_inside_fraction 1: every corner).
  const double needed = params_.min_inside_fraction * static_cast<double>(o.corners_O.size());
  if (inside >= needed - 1e-9) return Visibility::Visible;
  if (near) return Visibility::TooNear;
  if (far) return Visibility::TooFar;
  return aside ? Visibility::OutsideFrustum : Visibility::Visible;
}

Visibility ObjectDetector::visibilityFrom(const Pose3& X_WC, const DetectableObject& o) const {
  const Pose3& X_WO = o.placed->X_WO;
  if (const Visibility v = frustumTest(X_WC, X_WO, o); v != Visibility::Visible) return v;

  const Eigen::Vector3d camera_W = X_WC.translation();
  if (!o.type->lines_of_sight.empty()) {
    const Eigen::Vector3d to_camera = (camera_W - X_WO * o.centre_O).normalized();
    const double min_cos = std::cos(params_.favourable_angle_rad);
    const bool favourable =
        std::any_of(o.type->lines_of_sight.begin(), o.type->lines_of_sight.end(),
                    [&](const Eigen::Vector3d& l_O) {
                      return (X_WO.linear() * l_O).dot(to_camera) >= min_cos;
                    });
    if (!favourable) return Visibility::Unfavourable;
  }

  const double needed = params_.min_visible_fraction * static_cast<double>(o.samples_O.size());
  int reached = 0, left = static_cast<int>(o.samples_O.size());
  for (const auto& s_O : o.samples_O) {
    if (!world_.segmentBlocked(camera_W, X_WO * s_O, o.body, o.overlapping)) ++reached;
    --left;
    if (reached >= needed) return Visibility::Visible;
    if (reached + left < needed) break;  // cannot reach the share any more
  }
  return reached >= needed ? Visibility::Visible : Visibility::Occluded;
}

Visibility ObjectDetector::visibility(const CameraPoses& cameras, const DetectableObject& o) const {
  switch (params_.frustum_mode) {
    case StereoMode::Both: {
      const Visibility l = visibilityFrom(cameras.X_WL, o);
      return l != Visibility::Visible ? l : visibilityFrom(cameras.X_WRc, o);
    }
    case StereoMode::Either: {
      const Visibility l = visibilityFrom(cameras.X_WL, o);
      return l == Visibility::Visible                                  ? l
             : visibilityFrom(cameras.X_WRc, o) == Visibility::Visible ? Visibility::Visible
                                                                       : l;
    }
    case StereoMode::Left:
      return visibilityFrom(cameras.X_WL, o);
    case StereoMode::Right:
      return visibilityFrom(cameras.X_WRc, o);
  }
  return Visibility::OutsideFrustum;
}

std::vector<std::size_t> ObjectDetector::visibleObjects(
    const CameraPoses& cameras, const std::vector<std::string>& types) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (std::find(types.begin(), types.end(), objects_[i].placed->type) == types.end()) continue;
    if (visibility(cameras, objects_[i]) == Visibility::Visible) out.push_back(i);
  }
  return out;
}

}  // namespace asr::sim
