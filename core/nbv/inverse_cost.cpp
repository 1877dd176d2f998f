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
  if (p.cost_terms == CostTerms::Paper || (std::abs(dx) < 1e-5 && std::abs(dy) < 1e-5)) {
    c.base_rotation = 1.0 - std::abs(angleDifference(to.heading, from.heading)) / kTwoPi;
  } else {
    const double drive = std::atan2(dy, dx);
    c.base_rotation = 1.0 - (std::abs(angleDifference(from.heading, drive)) +
                             std::abs(angleDifference(to.heading, drive))) /
                                kTwoPi;
  }
  c.pan = axisTerm(to.pan - from.pan, p.ptu.pan_max - p.ptu.pan_min);
  c.tilt = axisTerm(to.tilt - from.tilt, p.ptu.tilt_max - p.ptu.tilt_min);
  double weighted_ptu = 0;
  if (p.cost_terms == CostTerms::Paper) {
    c.ptu_axis = PtuAxis::Both;
    weighted_ptu = p.omega_pan * c.pan + p.omega_tilt * c.tilt;
    const double w = p.omega_pan + p.omega_tilt;
    c.ptu = w > 0 ? weighted_ptu / w : 1.0;
  } else {
    // Both axes move at once, so the slower one decides (docs/original-system.md, NBV inverse
    // costs).
    const bool pan = !(p.omega_pan * c.pan > p.omega_tilt * c.tilt);
    c.ptu_axis = pan ? PtuAxis::Pan : PtuAxis::Tilt;
    c.ptu = pan ? c.pan : c.tilt;
    weighted_ptu = (pan ? p.omega_pan : p.omega_tilt) * c.ptu;
  }
  c.weighted_movement =
      p.omega_base * c.base_distance + weighted_ptu + p.omega_rotation * c.base_rotation;
  return c;
}

const char* toString(PtuAxis a) {
  switch (a) {
    case PtuAxis::Pan:
      return "pan";
    case PtuAxis::Tilt:
      return "tilt";
    case PtuAxis::Both:
      break;
  }
  return "both";
}

}  // namespace asr::nbv
