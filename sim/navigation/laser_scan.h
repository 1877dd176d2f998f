#pragma once
// A simulated 2D laser range finder (paper Fig. 7, 1: "robot pose localization with 2D laser
// scans"), for pictures: Bullet rays in a horizontal plane above the base, evenly spread over
// the field of view and centred on the heading.

#include <vector>

#include <Eigen/Core>

#include "core/scenario/scenario.h"
#include "sim/physics/collision_world.h"

namespace asr::sim {

struct LaserScan {
  std::vector<double> angles_rad;       // beam directions relative to the heading, rad
  std::vector<double> ranges_m;         // max_range_m where a beam hit nothing
  std::vector<Eigen::Vector3d> hits_W;  // the points hit (world), in beam order
};

// Throws std::invalid_argument for fewer than 1 beam or a non-positive range or fov.
LaserScan simulateLaserScan(const CollisionWorld& world, double x, double y, double heading,
                            const LaserParams& params);

}  // namespace asr::sim
