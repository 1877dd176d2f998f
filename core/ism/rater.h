#pragma once
// Ratings of a vote that supports a reference hypothesis (docs/original-system.md, ISM confidence):
// whether a back-projected object pose is close enough to the real one, and how much weight it
// contributes.

#include "core/geometry/pose.h"
#include "core/ism/recognition_parameters.h"

namespace asr::ism {

// Acceptance and rating of back-projections for one bin size b (metres) and angle θ_max (rad).
class Rater {
 public:
  Rater(RaterType type, double bin_size, double max_angle_deviation);

  // The back-projection acceptance test: squared distance <= 0.75 b² (distance <= √3/2·b).
  bool acceptsDistanceSquared(double d2) const { return d2 <= max_distance_squared_; }

  // The orientation acceptance test on |<q_expected, q_actual>| of two unit quaternions: the
  // angle between them is below θ_max exactly when |dot| > cos(θ_max / 2).
  bool acceptsAbsDot(double abs_dot) const { return abs_dot > min_abs_dot_; }

  // The rated weight of a supporting source of weight w with back-projection errors d2
  // (squared metres) and `angle` (rad): w for Simple; w - 1 + s_pos·s_ori for APO.
  double rate(double weight, double d2, double angle) const;

  RaterType type() const { return type_; }
  double maxDistanceSquared() const { return max_distance_squared_; }

 private:
  RaterType type_;
  double max_distance_squared_;
  double min_abs_dot_;
  double max_angle_;
  double two_sigma_squared_;
};

// The APORater position score exp(-d²/(2σ²)) with σ = 0.735534·b (0.5 at d = √3/2·b).
double apoPositionScore(double d2, double bin_size);

// The APORater orientation score 0.5 + 0.5·cos(π·Δθ/(2·θ_max)) for Δθ < 2·θ_max, else 0.
double apoOrientationScore(double angle, double max_angle_deviation);

}  // namespace asr::ism
