#include "tests/core/asr/fake_robot.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angles.h"
#include "core/geometry/stereo_frustum.h"
#include "core/robot/kinematics.h"

namespace asr::testing {
namespace {

OccupancyGrid floorMap(const Scenario& s) {
  const double res = 0.05;
  const int w = static_cast<int>(std::ceil(s.world.room_size.x() / res));
  const int h = static_cast<int>(std::ceil(s.world.room_size.y() / res));
  OccupancyGrid g(Eigen::Vector2d::Zero(), res, w, h, CellState::Free);
  for (const auto& f : s.world.furniture) {
    const Eigen::Vector2d c = f.X_WF.translation().head<2>();
    const Eigen::Vector2d half = 0.5 * f.size.head<2>();  // axis-aligned furniture only
    g.fillBox(c - half, c + half, CellState::Occupied);
  }
  return g;
}

// The simulated detector's rules without occlusion (sim/detection/object_detector.cpp): the whole
// box of the type's size (origin at its bottom centre) in both frustums, and a line of sight
// within favourable_angle_rad of the direction from the box centre to each camera.
bool detectable(const PlacedObject& o, const ObjectType& type, const CameraPoses& cameras,
                const Scenario& s) {
  const StereoFrustum view(cameras.X_WP, s.robot.mount.stereo_baseline, s.robot.frustum);
  const Eigen::Vector3d half = 0.5 * type.size;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner_O((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                                   i & 4 ? type.size.z() : 0.0);
    if (!view.contains(o.X_WO * corner_O, StereoMode::Both)) return false;
  }
  if (type.lines_of_sight.empty()) return true;
  const Eigen::Vector3d centre_W = o.X_WO * Eigen::Vector3d(0, 0, half.z());
  const double min_cos = std::cos(s.simulation.detection.favourable_angle_rad);
  for (const Pose3* X_WC : {&cameras.X_WL, &cameras.X_WRc}) {
    const Eigen::Vector3d to_camera = (X_WC->translation() - centre_W).normalized();
    const bool favourable = std::any_of(type.lines_of_sight.begin(), type.lines_of_sight.end(),
                                        [&](const Eigen::Vector3d& l_O) {
                                          return (o.X_WO.linear() * l_O).dot(to_camera) >= min_cos;
                                        });
    if (!favourable) return false;
  }
  return true;
}

}  // namespace

FakeRobot::FakeRobot(const Scenario& scenario, const Constellation& constellation,
                     std::shared_ptr<const IdentityCatalogue> catalogue)
    : scenario_(scenario),
      constellation_(constellation),
      catalogue_(std::move(catalogue)),
      grid_(floorMap(scenario)),
      config_(configurationOf(constellation.robot_start)) {}

CameraPoses FakeRobot::cameraPoses() const {
  return asr::cameraPoses(scenario_.robot.mount, config_);
}

MoveResult FakeRobot::moveTo(const RobotConfiguration& goal) {
  MoveResult m;
  m.reached = config_;
  if (refuse_moves || grid_.stateAt({goal.x, goal.y}) != CellState::Free) {
    m.status = MoveStatus::Unreachable;
    m.message = "goal blocked";
    return m;
  }
  m.distance_m = std::hypot(goal.x - config_.x, goal.y - config_.y);
  m.duration_s =
      m.distance_m / scenario_.robot.max_linear_speed +
      std::abs(angleDifference(goal.heading, config_.heading)) / scenario_.robot.max_angular_speed;
  if (trace_spacing_m > 0) {
    const Eigen::Vector2d from(config_.x, config_.y), to(goal.x, goal.y);
    const int points = static_cast<int>(std::ceil(m.distance_m / trace_spacing_m));
    for (int i = 1; i <= points; ++i) m.path_W.push_back(from + (to - from) * i / points);
  }
  config_ = goal;
  m.reached = goal;
  time_ += m.duration_s;
  return m;
}

DetectionResult FakeRobot::detect(const std::vector<TypeId>& types) {
  searches.push_back(typeNames(*catalogue_, types));
  const std::vector<std::string>& names = searches.back();
  DetectionResult r;
  const CameraPoses cameras = cameraPoses();
  for (const auto& o : constellation_.objects) {
    if (std::find(names.begin(), names.end(), o.type) == names.end()) continue;
    if (detectable(o, *scenario_.findType(o.type), cameras, scenario_))
      r.detections.push_back({*catalogue_->findObject(o.type, o.id), o.X_WO});
  }
  r.detections.insert(r.detections.end(), phantoms.begin(), phantoms.end());
  for (const TypeId t : types) r.duration_s += catalogue_->type(t).detection_runtime_s;
  time_ += r.duration_s;
  return r;
}

std::vector<ObjectId> FakeRobot::visibleFrom(const RobotConfiguration& at) const {
  const CameraPoses cameras = asr::cameraPoses(scenario_.robot.mount, at);
  std::vector<ObjectId> out;
  for (const auto& o : constellation_.objects)
    if (detectable(o, *scenario_.findType(o.type), cameras, scenario_))
      out.push_back(*catalogue_->findObject(o.type, o.id));
  return out;
}

}  // namespace asr::testing
