#include "core/nbv/nbv_parameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asr::nbv {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("invalid NBV parameter: " + what);
}

bool finite(double v) { return std::isfinite(v); }

template <typename E>
E parseEnum(const std::string& s, std::initializer_list<E> values, const char* what) {
  std::string names;
  for (E v : values) {
    if (s == toString(v)) return v;
    names += (names.empty() ? "" : ", ") + std::string(toString(v));
  }
  throw std::invalid_argument("unknown " + std::string(what) + " '" + s + "' (expected one of " +
                              names + ")");
}

}  // namespace

NbvParameters nbvParametersFrom(const NbvParams& nbv, const Robot& robot) {
  NbvParameters p;
  p.frustum = robot.frustum;
  p.stereo_baseline = robot.mount.stereo_baseline;
  p.ptu = robot.ptu;
  p.mount = robot.mount;
  // Views keep a clearance beyond the footprint, as the original's costmap threshold did (about
  // 9 cm beyond the inscribed radius; docs/original-system.md, NBV occupancy threshold), so navigation can still reach them.
  p.robot_radius = robot.radius + nbv.clearance;
  p.sphere_samples = nbv.sphere_samples;
  p.hex_radius = nbv.hex_radius;
  p.epsilon = nbv.epsilon;
  p.max_iterations = nbv.max_iterations;
  p.normal_angle_threshold = nbv.normal_angle_threshold;
  p.update_angle_threshold = nbv.update_angle_threshold;
  p.omega_utility = nbv.omega_utility;
  p.omega_pan = nbv.omega_pan;
  p.omega_tilt = nbv.omega_tilt;
  p.omega_rotation = nbv.omega_rotation;
  p.omega_base = nbv.omega_base;
  p.omega_recognition = nbv.omega_recognition;
  p.sigma_base = nbv.sigma_base;
  validate(p);
  return p;
}

void validate(const NbvParameters& p) {
  validate(p.frustum);
  require(finite(p.stereo_baseline) && p.stereo_baseline >= 0, "stereo_baseline must be >= 0");
  require(finite(p.ptu.pan_min) && finite(p.ptu.pan_max) && p.ptu.pan_min <= p.ptu.pan_max,
          "ptu pan_min must be <= pan_max");
  require(finite(p.ptu.tilt_min) && finite(p.ptu.tilt_max) && p.ptu.tilt_min <= p.ptu.tilt_max &&
              p.ptu.tilt_min >= -kPi / 2 && p.ptu.tilt_max <= kPi / 2,
          "ptu tilt limits must satisfy -90 deg <= tilt_min <= tilt_max <= 90 deg");
  require(p.mount.ptu_position_R.allFinite() && p.mount.pivot_offset_T.allFinite(),
          "mount offsets must be finite");
  require(finite(p.robot_radius) && p.robot_radius >= 0, "robot_radius must be >= 0");
  require(p.sphere_samples >= 1, "sphere_samples must be >= 1");
  require(finite(p.hex_radius) && p.hex_radius > 0, "hex_radius must be > 0");
  require(finite(p.start_spacing) && p.start_spacing > 0, "start_spacing must be > 0");
  require(finite(p.min_spacing) && p.min_spacing > 0 && p.min_spacing <= p.start_spacing,
          "min_spacing must be in (0, start_spacing]");
  require(finite(p.spacing_exponent) && p.spacing_exponent >= 0 && p.spacing_exponent <= 2,
          "spacing_exponent must be in [0, 2]");
  require(finite(p.box_radii) && p.box_radii >= 0, "box_radii must be >= 0");
  require(p.threads >= 1 && p.threads <= 256, "threads must be in [1, 256]");
  require(finite(p.epsilon) && p.epsilon >= 0, "epsilon must be >= 0");
  require(finite(p.position_threshold) && p.position_threshold >= 0,
          "position_threshold must be >= 0");
  require(p.max_iterations >= 1, "max_iterations must be >= 1");
  require(finite(p.normal_angle_threshold) && p.normal_angle_threshold > 0 &&
              p.normal_angle_threshold <= kPi,
          "normal_angle_threshold must be in (0, pi]");
  require(finite(p.update_angle_threshold) && p.update_angle_threshold > 0 &&
              p.update_angle_threshold <= kPi,
          "update_angle_threshold must be in (0, pi]");
  for (const auto& [w, name] : {std::pair{p.omega_utility, "omega_utility"},
                                {p.omega_pan, "omega_pan"},
                                {p.omega_tilt, "omega_tilt"},
                                {p.omega_rotation, "omega_rotation"},
                                {p.omega_base, "omega_base"},
                                {p.omega_recognition, "omega_recognition"}})
    require(finite(w) && w >= 0, std::string(name) + " must be >= 0");
  require(p.omega_utility > 0, "omega_utility must be > 0");
  require(finite(p.sigma_base) && p.sigma_base > 0, "sigma_base must be > 0");
}

double inverseCostNormalization(const NbvParameters& p) {
  return p.omega_base + std::max(p.omega_pan, p.omega_tilt) + p.omega_rotation +
         p.omega_recognition;
}

double ratingNormalization(const NbvParameters& p) {
  return p.omega_utility + inverseCostNormalization(p);
}

const char* toString(Aggregation a) {
  return a == Aggregation::WeightedSum ? "weighted_sum" : "mean_times_inverse_cost";
}
const char* toString(ObjectSetSearch s) {
  return s == ObjectSetSearch::PerType ? "per_type" : "power_set";
}
const char* toString(LineReference r) { return r == LineReference::Ray ? "ray" : "optical_axis"; }
const char* toString(StopRule r) {
  return r == StopRule::RatingChange ? "rating_change" : "position_change";
}

const char* toString(SpacingRule r) {
  return r == SpacingRule::Doubling ? "doubling" : "original";
}

Aggregation parseAggregation(const std::string& s) {
  return parseEnum(s, {Aggregation::WeightedSum, Aggregation::MeanTimesInverseCost},
                   "aggregation");
}
ObjectSetSearch parseObjectSetSearch(const std::string& s) {
  return parseEnum(s, {ObjectSetSearch::PerType, ObjectSetSearch::PowerSet}, "object set search");
}
LineReference parseLineReference(const std::string& s) {
  return parseEnum(s, {LineReference::Ray, LineReference::OpticalAxis}, "line reference");
}
StopRule parseStopRule(const std::string& s) {
  return parseEnum(s, {StopRule::RatingChange, StopRule::PositionChange}, "stop rule");
}

SpacingRule parseSpacingRule(const std::string& s) {
  return parseEnum(s, {SpacingRule::Doubling, SpacingRule::Original}, "spacing rule");
}

}  // namespace asr::nbv
