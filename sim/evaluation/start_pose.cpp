#include "sim/evaluation/start_pose.h"

#include <cmath>

#include "core/evaluation/seeded_draws.h"
#include "core/geometry/angles.h"
#include "core/robot/inverse_kinematics.h"
#include "core/robot/kinematics.h"
#include "sim/detection/object_detector.h"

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

std::optional<DrawnStart> drawStart(const Scenario& s, const Constellation& c,
                                    const RunWorld& world, MeshLibrary& meshes,
                                    std::mt19937_64& rng, std::string& failure, int max_tries) {
  using evaluation::uniformIn;
  if (c.objects.empty()) {
    failure = "the constellation has no object to start in front of";
    return std::nullopt;
  }
  const ObjectDetector detector(s, c, *world.collision, meshes);
  const Robot& robot = s.robot;
  const OccupancyGrid inflated = world.floor.inflated(robot.radius);
  const std::vector<bool> reachable =
      reachableCells(inflated, Eigen::Vector2d(c.robot_start.x, c.robot_start.y));
  const double body_radius = robot.radius + s.simulation.navigation.clearance_m;
  const double body_height = robot.mount.ptu_position_R.z();

  const int index = evaluation::uniformIndex(rng, static_cast<int>(detector.objects().size()));
  const DetectableObject& target = detector.objects()[index];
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
    if (!config) continue;
    const auto cell = inflated.cellOf(Eigen::Vector2d(config->x, config->y));
    if (!cell || !reachable[static_cast<std::size_t>(cell->y()) * inflated.width() + cell->x()])
      continue;
    if (world.collision->cylinderCollides(config->x, config->y, body_radius, body_height)) continue;
    if (detector.visibility(cameraPoses(robot.mount, *config), target) != Visibility::Visible)
      continue;
    return DrawnStart{{config->x, config->y, config->heading, config->pan, config->tilt},
                      target.owner};
  }
  failure = "no free start in " + std::to_string(max_tries) + " tries from which " + target.owner +
            " is detected";
  return std::nullopt;
}

}  // namespace asr::sim
