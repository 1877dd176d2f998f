#pragma once
// A view straight at a point from a free base position about a metre away (docs/strategies.md):
// what the relation-free example strategies look with. Base positions lie on rings 0.9, 1.2 and
// 1.5 m around the point (24 bearings each); the nearest ring with a free position wins, and on
// it the position nearest the robot.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/occupancy_grid.h"
#include "core/robot/kinematics.h"
#include "core/robot/robot_description.h"

namespace asr {

// The configuration whose camera pivot looks at `point_W` from a base cell that is free in
// `free` (the floor map inflated by the robot's radius), nearest `from` on the nearest ring;
// nothing when no ring has a free position the PTU can aim from.
std::optional<RobotConfiguration> viewAt(const Eigen::Vector3d& point_W,
                                         const RobotConfiguration& from, const OccupancyGrid& free,
                                         const Robot& robot);

// Every view at `point_W` from base positions on rings of these radii (m, 24 bearings each) that
// is free in `free` and aimable: the candidates of the oracle's plan.
inline const std::vector<double> kViewRings{0.9, 1.2, 1.5};
std::vector<RobotConfiguration> viewsAround(const Eigen::Vector3d& point_W,
                                            const OccupancyGrid& free, const Robot& robot,
                                            const std::vector<double>& rings = kViewRings);

// Views at `point_W` from the rings' base positions that lie along `directions_W` (unit vectors
// from the point outward, e.g. an object's lines of sight in the world; their horizontal parts
// count), free in `free` and aimable, ordered by distance from `from`, nearest first.
std::vector<RobotConfiguration> viewsAlong(const Eigen::Vector3d& point_W,
                                           const std::vector<Eigen::Vector3d>& directions_W,
                                           const RobotConfiguration& from,
                                           const OccupancyGrid& free, const Robot& robot);

}  // namespace asr
