#include "core/nbv/inverse_cost.h"

#include <cmath>

#include "core/geometry/angles.h"

namespace asr::nbv {
namespace {

// 1 - |delta| / span, and 1 for a degenerate span (the axis cannot move, so moving is free).
double axisTerm(double delta, double span) { return span > 0 ? 1.0 - std::abs(delta) / span : 1.0; }

}  // namespace

InverseCosts movementInverseCosts(const RobotConfiguration& from, const RobotConfiguration& to,
                                  const NbvParameters& p) {
  InverseCosts c;
  const double dx = to.x - from.x, dy = to.y - from.y;
  c.base_distance = std::exp(-(dx * dx + dy * dy) / (2.0 * p.sigma_base * p.sigma_base));
  if (std::abs(dx) < 1e-5 && std::abs(dy) < 1e-5) {
    c.base_rotation = 1.0 - std::abs(angleDifference(to.heading, from.heading)) / kTwoPi;
  } else {
    const double drive = std::atan2(dy, dx);
    c.base_rotation = 1.0 - (std::abs(angleDifference(from.heading, drive)) +
                             std::abs(angleDifference(to.heading, drive))) /
                                kTwoPi;
  }
  c.pan = axisTerm(to.pan - from.pan, p.ptu.pan_max - p.ptu.pan_min);
  c.tilt = axisTerm(to.tilt - from.tilt, p.ptu.tilt_max - p.ptu.tilt_min);
  // Both axes move at once, so the slower one decides (docs/original-system.md, NBV inverse costs).
  c.ptu_uses_pan = !(p.omega_pan * c.pan > p.omega_tilt * c.tilt);
  c.ptu = c.ptu_uses_pan ? c.pan : c.tilt;
  const double w_ptu = c.ptu_uses_pan ? p.omega_pan : p.omega_tilt;
  c.weighted_movement =
      p.omega_base * c.base_distance + w_ptu * c.ptu + p.omega_rotation * c.base_rotation;
  return c;
}

}  // namespace asr::nbv
