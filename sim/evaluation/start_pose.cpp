#include "sim/evaluation/start_pose.h"

#include <cmath>

#include "core/evaluation/seeded_draws.h"
#include "core/geometry/angles.h"
#include "core/robot/inverse_kinematics.h"
#include "core/robot/kinematics.h"

namespace asr::sim {
namespace {

// The tilt that points the pivot's view axis at a point `rise` (m) above the floor, `reach` (m)
// away horizontally, with the pivot at the height the mount gives for that tilt.
double tiltTowards(const CameraMount& mount, double reach, double rise) {
  double tilt = 0.0;
  for (int i = 0; i < 8; ++i) tilt = std::atan2(rise - pivotHeight(mount, tilt), reach);
  return tilt;
}

}  // namespace

StartPoses::StartPoses(const Scenario& s, const Constellation& c, const RunWorld& world,
                       MeshLibrary& meshes)
    : s_(s),
      world_(world),
      detector_(s, c, *world.collision, meshes),
      inflated_(world.floor.inflated(s.robot.radius)),
      reachable_(reachableCells(inflated_, Eigen::Vector2d(c.robot_start.x, c.robot_start.y))) {}

bool StartPoses::isFree(double x, double y) const {
  const auto cell = inflated_.cellOf(Eigen::Vector2d(x, y));
  if (!cell || !reachable_[static_cast<std::size_t>(cell->y()) * inflated_.width() + cell->x()])
    return false;
  const double body_radius = s_.robot.radius + s_.simulation.navigation.clearance_m;
  return !world_.collision->cylinderCollides(x, y, body_radius, s_.robot.mount.ptu_position_R.z());
}

std::optional<RobotStart> StartPoses::viewOf(int index, std::mt19937_64& rng, int max_tries) const {
  using evaluation::uniformIn;
  const Robot& robot = s_.robot;
  const DetectableObject& target = detector_.objects().at(index);
  const Eigen::Vector3d centre_W = target.placed->X_WO * target.centre_O;
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    const double reach = uniformIn(rng, 0.2, robot.frustum.fcp);
    const double bearing = uniformIn(rng, 0.0, 2.0 * kPi);
    const double pan = uniformIn(rng, robot.ptu.pan_min, robot.ptu.pan_max);
    const double tilt = tiltTowards(robot.mount, reach, centre_W.z());
    if (tilt < robot.ptu.tilt_min || tilt > robot.ptu.tilt_max) continue;
    const Eigen::Vector2d pivot =
        centre_W.head<2>() - reach * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    const Pose3 X_WP = reachablePivotPose(robot.mount, pivot.x(), pivot.y(), bearing, tilt);
    const auto config = configurationForView(robot.mount, robot.ptu, X_WP, bearing - pan);
    if (!config || !isFree(config->x, config->y)) continue;
    if (detector_.visibility(cameraPoses(robot.mount, *config), target) != Visibility::Visible)
      continue;
    return RobotStart{config->x, config->y, config->heading, config->pan, config->tilt};
  }
  return std::nullopt;
}

std::optional<DrawnStart> drawStart(const StartPoses& poses, std::mt19937_64& rng,
                                    std::string& failure, int max_tries) {
  if (poses.objects().empty()) {
    failure = "the constellation has no object to start in front of";
    return std::nullopt;
  }
  const int index = evaluation::uniformIndex(rng, static_cast<int>(poses.objects().size()));
  const std::string& owner = poses.objects()[index].owner;
  if (const auto start = poses.viewOf(index, rng, max_tries)) return DrawnStart{*start, owner};
  failure = "no free start in " + std::to_string(max_tries) + " tries from which " + owner +
            " is detected";
  return std::nullopt;
}

std::optional<DrawnStart> drawStart(const Scenario& s, const Constellation& c,
                                    const RunWorld& world, MeshLibrary& meshes,
                                    std::mt19937_64& rng, std::string& failure, int max_tries) {
  const StartPoses poses(s, c, world, meshes);
  return drawStart(poses, rng, failure, max_tries);
}

std::optional<RobotStart> drawBlindStart(const Scenario& s, const StartPoses& poses,
                                         std::mt19937_64& rng, std::string& failure,
                                         int max_tries) {
  using evaluation::uniformIn;
  const PanTiltUnit& ptu = s.robot.ptu;
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    const double x = uniformIn(rng, 0.0, s.world.room_size.x());
    const double y = uniformIn(rng, 0.0, s.world.room_size.y());
    const double heading = uniformIn(rng, -kPi, kPi);
    const double pan = uniformIn(rng, ptu.pan_min, ptu.pan_max);
    const double tilt = uniformIn(rng, ptu.tilt_min, ptu.tilt_max);
    if (poses.isFree(x, y)) return RobotStart{x, y, heading, pan, tilt};
  }
  failure = "no free position in " + std::to_string(max_tries) + " draws over the room";
  return std::nullopt;
}

}  // namespace asr::sim
