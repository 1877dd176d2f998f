#include "sim/navigation/laser_scan.h"

#include <cmath>
#include <stdexcept>

namespace asr::sim {

LaserScan simulateLaserScan(const CollisionWorld& world, double x, double y, double heading,
                            const LaserParams& params) {
  if (params.beams < 1 || !(params.max_range_m > 0) || !(params.fov_rad > 0))
    throw std::invalid_argument("laser scan: need beams >= 1, max range > 0 and fov > 0");
  LaserScan scan;
  const Eigen::Vector3d origin(x, y, params.height_m);
  for (int i = 0; i < params.beams; ++i) {
    const double a =
        params.beams == 1 ? 0.0 : -params.fov_rad / 2 + params.fov_rad * i / (params.beams - 1);
    const Eigen::Vector3d dir(std::cos(heading + a), std::sin(heading + a), 0.0);
    const auto hit = world.castRay(origin, origin + params.max_range_m * dir);
    scan.angles_rad.push_back(a);
    scan.ranges_m.push_back(hit ? hit->fraction * params.max_range_m : params.max_range_m);
    if (hit) scan.hits_W.push_back(hit->point_W);
  }
  return scan;
}

}  // namespace asr::sim
