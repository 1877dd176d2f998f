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
  config_ = goal;
  m.reached = goal;
  time_ += m.duration_s;
  return m;
}

DetectionResult FakeRobot::detect(const std::vector<TypeId>& types) {
  searches.push_back(typeNames(*catalogue_, types));
  const std::vector<std::string>& names = searches.back();
  DetectionResult r;
  const StereoFrustum view(cameraPoses().X_WP, scenario_.robot.mount.stereo_baseline,
                           scenario_.robot.frustum);
  for (const auto& o : constellation_.objects) {
    if (std::find(names.begin(), names.end(), o.type) == names.end()) continue;
    if (view.contains(o.X_WO.translation(), StereoMode::Both))
      r.detections.push_back({*catalogue_->findObject(o.type, o.id), o.X_WO});
  }
  for (const TypeId t : types) r.duration_s += catalogue_->type(t).detection_runtime_s;
  time_ += r.duration_s;
  return r;
}

}  // namespace asr::testing
