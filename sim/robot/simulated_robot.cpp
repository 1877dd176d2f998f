#include "sim/robot/simulated_robot.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/common/random.h"
#include "core/geometry/angles.h"
#include "core/scenario/scenario_catalogue.h"
#include "sim/detection/detection_noise.h"
#include "sim/navigation/path_follower.h"
#include "sim/robot/ptu_pose_correction.h"

namespace asr::sim {
namespace {

constexpr int kNoiseDraws = 10;  // tries for a noisy final pose that is free

PlannerOptions plannerOptions(const Scenario& s) {
  PlannerOptions o;
  o.robot_radius = s.robot.radius;
  o.clearance = s.simulation.navigation.clearance_m;
  o.max_expansions = s.simulation.navigation.max_planner_expansions;
  return o;
}

FollowerOptions followerOptions(const SimulationParams& p) {
  FollowerOptions o;
  o.time_step_s = p.time_step_s;
  o.goal_tolerance_m = p.navigation.goal_tolerance_m;
  o.goal_tolerance_rad = p.navigation.goal_tolerance_rad;
  o.max_time_s = p.navigation.max_drive_time_s;
  return o;
}

const char* describe(FollowStatus s) {
  switch (s) {
    case FollowStatus::Reached:
      return "reached";
    case FollowStatus::Blocked:
      return "the body would collide on the way";
    case FollowStatus::TimedOut:
      return "the maximum drive time ran out";
    case FollowStatus::Missed:
      return "the base stopped outside the goal tolerance";
  }
  return "?";
}

std::string formatXY(double x, double y) {
  std::ostringstream s;
  s << '(' << x << ", " << y << ')';
  return s.str();
}

}  // namespace

SimulatedRobot::SimulatedRobot(const Scenario& scenario, const Constellation& constellation,
                               MeshLibrary& meshes, std::uint64_t seed)
    : SimulatedRobot(
          scenario, constellation, buildRunWorld(scenario, constellation, meshes),
          std::make_shared<const IdentityCatalogue>(catalogueOf(scenario, constellation)), meshes,
          seed) {}

SimulatedRobot::SimulatedRobot(const Scenario& scenario, const Constellation& constellation,
                               std::shared_ptr<const RunWorld> world,
                               std::shared_ptr<const IdentityCatalogue> catalogue,
                               MeshLibrary& meshes, std::uint64_t seed)
    : scenario_(scenario),
      constellation_(constellation),
      rng_(seed),
      world_(std::move(world)),
      catalogue_(std::move(catalogue)),
      body_height_(scenario_.robot.mount.ptu_position_R.z()),
      planner_(world_->floor, plannerOptions(scenario_)),
      detector_(scenario_, constellation_, *world_->collision, meshes),
      base_(scenario_.robot, BaseState{constellation_.robot_start.x, constellation_.robot_start.y,
                                       constellation_.robot_start.heading}),
      ptu_(scenario_.robot.ptu,
           PanTilt{constellation_.robot_start.pan, constellation_.robot_start.tilt}) {
  if (!(scenario_.simulation.time_step_s > 0))
    throw std::invalid_argument("simulation.time_step must be > 0");
  if (bodyCollides(base_.state().x, base_.state().y))
    throw std::invalid_argument("the robot start " + formatXY(base_.state().x, base_.state().y) +
                                " of constellation " + std::to_string(constellation_.number) +
                                " collides with the world");
  path_driven_.emplace_back(base_.state().x, base_.state().y);
  for (const DetectableObject& o : detector_.objects()) {
    const auto id = catalogue_->findObject(o.placed->type, o.placed->id);
    if (!id)
      throw std::invalid_argument("object " + o.owner + " of constellation " +
                                  std::to_string(constellation_.number) +
                                  " is not in the run's catalogue");
    object_ids_.push_back(*id);
  }
}

RobotConfiguration SimulatedRobot::configuration() const {
  const BaseState& b = base_.state();
  return RobotConfiguration{b.x, b.y, b.heading, ptu_.current().pan, ptu_.current().tilt};
}

CameraPoses SimulatedRobot::cameraPoses() const {
  return asr::cameraPoses(robot().mount, configuration());
}

bool SimulatedRobot::bodyCollides(double x, double y) const {
  return world_->collision->cylinderCollides(x, y, robot().radius, body_height_);
}

LaserScan SimulatedRobot::laserScan() const {
  const BaseState& b = base_.state();
  return simulateLaserScan(*world_->collision, b.x, b.y, b.heading, scenario_.simulation.laser);
}

void SimulatedRobot::applyPositioningNoise() {
  const NavigationParams& nav = scenario_.simulation.navigation;
  BaseState s = base_.state();
  for (int i = 0; i < kNoiseDraws; ++i) {
    // Two outputs per normal draw (core/common/random.h); no draw for a zero noise.
    const double dx = nav.position_noise_m > 0 ? normal(rng_, 0.0, nav.position_noise_m) : 0.0;
    const double dy = nav.position_noise_m > 0 ? normal(rng_, 0.0, nav.position_noise_m) : 0.0;
    const double dth = nav.heading_noise_rad > 0 ? normal(rng_, 0.0, nav.heading_noise_rad) : 0.0;
    if (bodyCollides(s.x + dx, s.y + dy)) continue;  // never end up inside furniture
    s.x += dx;
    s.y += dy;
    s.heading = wrapToPi(s.heading + dth);
    s.v = s.w = 0;
    base_.setState(s);
    if (path_driven_.back() != Eigen::Vector2d(s.x, s.y)) path_driven_.emplace_back(s.x, s.y);
    return;
  }
}

MoveResult SimulatedRobot::moveTo(const RobotConfiguration& goal) {
  MoveResult result;
  const NavigationParams& nav = scenario_.simulation.navigation;
  if (!std::isfinite(goal.x) || !std::isfinite(goal.y) || !std::isfinite(goal.heading) ||
      !std::isfinite(goal.pan) || !std::isfinite(goal.tilt)) {
    result.status = MoveStatus::Unreachable;
    result.reached = configuration();
    result.message = "the goal is not finite";
    return result;
  }
  const BaseState start = base_.state();
  const Eigen::Vector2d from(start.x, start.y), to(goal.x, goal.y);
  const bool there =
      (to - from).norm() <= nav.goal_tolerance_m &&
      std::abs(angleDifference(goal.heading, start.heading)) <= nav.goal_tolerance_rad;
  double drive_s = 0;
  if (!there) {
    std::string blocked;
    if (bodyCollides(goal.x, goal.y)) {
      blocked = "goal " + formatXY(goal.x, goal.y) + " blocked: the body would collide there";
    } else {
      const Plan plan = planner_.plan(from, to);
      if (plan.status == PlanStatus::Found)
        last_plan_ = plan.waypoints_W;
      else
        blocked = std::string("no path to ") + formatXY(goal.x, goal.y) + ": " +
                  toString(plan.status) + " after " + std::to_string(plan.expansions) +
                  " expansions";
    }
    if (!blocked.empty()) {
      result.status = MoveStatus::Unreachable;
      result.reached = configuration();
      result.message = blocked;
      return result;
    }
    const std::size_t traced = path_driven_.size();
    const PathFollower follower(followerOptions(scenario_.simulation));
    const FollowResult f = follower.follow(
        base_, last_plan_, goal.heading, [this](double x, double y) { return bodyCollides(x, y); },
        path_driven_);
    drive_s = f.duration_s;
    result.distance_m = f.distance_m;
    distance_ += f.distance_m;
    if (f.status == FollowStatus::Reached) {
      applyPositioningNoise();
    } else {
      result.status = MoveStatus::Aborted;
      result.message = std::string("stopped at ") + formatXY(base_.state().x, base_.state().y) +
                       ": " + describe(f.status);
    }
    result.path_W.assign(path_driven_.begin() + static_cast<std::ptrdiff_t>(traced),
                         path_driven_.end());
  }
  // The PTU turns to the goal's angles while the base drives, then corrects for where the base
  // really stopped (docs/original-system.md, PTU pose correction and Indirect search,
  // MOVE_ROBOT_TO_VIEW).
  const double ptu_during = ptu_.moveTo(PanTilt{goal.pan, goal.tilt});
  double ptu_after = 0;
  if (result.status == MoveStatus::Reached) {
    const BaseState& b = base_.state();
    ptu_after = ptu_.moveTo(aimAt(robot(), b.x, b.y, b.heading, viewCentre(robot(), goal)));
  }
  clock_.advance(Activity::Driving, drive_s);
  clock_.advance(Activity::Ptu, std::max(0.0, ptu_during - drive_s) + ptu_after);
  result.duration_s = std::max(drive_s, ptu_during) + ptu_after;
  result.reached = configuration();
  return result;
}

DetectionResult SimulatedRobot::detect(const std::vector<TypeId>& types) {
  const DetectionSimParams& p = scenario_.simulation.detection;
  std::vector<TypeId> searched;
  std::vector<std::string> searched_names;  // the detector's (the world's) names of them
  double duration = p.startup_s;
  for (const TypeId t : types) {
    const ObjectType& type = catalogue_->type(t);
    if (std::find(searched.begin(), searched.end(), t) != searched.end()) continue;
    searched.push_back(t);
    searched_names.push_back(type.name);
    duration += type.detection_runtime_s;
  }
  DetectionResult result;
  const CameraPoses cameras = cameraPoses();
  // One bernoulli draw per visible object and per searched type, also for a zero rate.
  for (const std::size_t i : detector_.visibleObjects(cameras, searched_names)) {
    const PlacedObject& o = *detector_.objects()[i].placed;
    if (bernoulli(rng_, p.false_negative_rate)) continue;
    result.detections.push_back(Detection{
        object_ids_[i], perturbPose(o.X_WO, p.position_noise_m, p.orientation_noise_rad, rng_)});
  }
  for (const TypeId t : searched) {
    if (!bernoulli(rng_, p.false_positive_rate)) continue;
    // A wrong pose claiming to be an object of the type: one of the constellation's, else one
    // the catalogue knows (a scene model's); a type without any object cannot be claimed.
    std::vector<ObjectId> ids;
    for (std::size_t i = 0; i < object_ids_.size(); ++i)
      if (catalogue_->typeOf(object_ids_[i]) == t) ids.push_back(object_ids_[i]);
    if (ids.empty()) ids = catalogue_->objectsOf(t);
    if (ids.empty()) continue;
    const ObjectId id = ids[uniformIndex(rng_, ids.size())];
    result.detections.push_back(
        Detection{id, falsePositivePose(cameras.X_WP, robot().frustum, rng_)});
  }
  clock_.advance(Activity::Detection, duration);
  result.duration_s = duration;
  return result;
}

}  // namespace asr::sim
