#include "core/nbv/nbv_parameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asr::nbv {
namespace {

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

NbvParameters::NbvParameters(const NbvSettings& settings, const Robot& robot)
    : NbvSettings(settings),
      frustum(robot.frustum),
      ptu(robot.ptu),
      mount(robot.mount),
      robot_radius(robot.radius + settings.clearance) {}

ParameterErrors NbvSettings::validate() const {
  ParameterCheck c;
  // Rating time and the view index grow linearly with the orientations, the positions of the
  // first grid as 1 / spacing^2; later grids of the doubling rule hold about as many each, so
  // min_spacing only sets how many steps there may be (max_iterations bounds them).
  c.positiveCount("sphere_samples", sphere_samples);
  c.atMost("sphere_samples", sphere_samples, 10000, "the view index and every rating grow with it");
  c.positive("start_spacing", start_spacing);
  c.atLeast("start_spacing", start_spacing, 0.01, "the first grid grows as 1 / spacing^2");
  if (!(std::isfinite(min_spacing) && min_spacing > 0 && min_spacing <= start_spacing))
    c.fail("min_spacing", "must be in (0, start_spacing]");
  c.positive("hex_radius", hex_radius);
  c.atLeast("hex_radius", hex_radius, 0.01, "positions per step grow as 1 / radius^2");
  c.inRange("spacing_exponent", spacing_exponent, 0, 2, false, false);
  c.positive("box_radii", box_radii);
  c.nonNegative("epsilon", epsilon);
  c.nonNegative("position_threshold", position_threshold);
  c.positiveCount("max_iterations", max_iterations);
  c.atMost("max_iterations", max_iterations, 100, "each iteration rates a whole grid");
  c.degreesInRange("normal_angle_threshold", normal_angle_threshold, 0, 180, true, false);
  c.degreesInRange("update_angle_threshold", update_angle_threshold, 0, 180, true, false);
  // w_U divides the utility term of both rewards: 0 would leave a reward without utility.
  c.positive("omega_utility", omega_utility);
  c.nonNegative("omega_pan", omega_pan);
  c.nonNegative("omega_tilt", omega_tilt);
  c.nonNegative("omega_rotation", omega_rotation);
  c.nonNegative("omega_base", omega_base);
  c.nonNegative("omega_recognition", omega_recognition);
  c.positive("sigma_base", sigma_base);
  c.nonNegative("clearance", clearance);
  if (threads < 1 || threads > 256) c.fail("threads", "must be in [1, 256]");
  return std::move(c).errors();
}

ParameterErrors NbvParameters::validate() const {
  ParameterErrors errors = prefixed("nbv", NbvSettings::validate());
  ParameterCheck c;
  c.degreesInRange("robot.frustum.fovx", frustum.fovx, 0, 180, true, true);
  c.degreesInRange("robot.frustum.fovy", frustum.fovy, 0, 180, true, true);
  c.positive("robot.frustum.ncp", frustum.ncp);
  if (!(std::isfinite(frustum.fcp) && frustum.fcp > frustum.ncp))
    c.fail("robot.frustum.fcp", "must be greater than ncp");
  c.degreesInRange("robot.ptu.pan_min", ptu.pan_min, -180, 180, false, false);
  c.degreesInRange("robot.ptu.pan_max", ptu.pan_max, -180, 180, false, false);
  if (ptu.pan_min > ptu.pan_max) c.fail("robot.ptu.pan_min", "must be <= pan_max");
  c.degreesInRange("robot.ptu.tilt_min", ptu.tilt_min, -90, 90, false, false);
  c.degreesInRange("robot.ptu.tilt_max", ptu.tilt_max, -90, 90, false, false);
  if (ptu.tilt_min > ptu.tilt_max) c.fail("robot.ptu.tilt_min", "must be <= tilt_max");
  c.positive("robot.ptu.pan_speed", ptu.pan_speed);
  c.positive("robot.ptu.tilt_speed", ptu.tilt_speed);
  if (!mount.ptu_position_R.allFinite()) c.fail("robot.mount.ptu_position", "must be finite");
  if (!mount.pivot_offset_T.allFinite()) c.fail("robot.mount.pivot_offset", "must be finite");
  c.nonNegative("robot.mount.stereo_baseline", mount.stereo_baseline);
  c.nonNegative("robot.radius", robot_radius);
  for (ParameterError& e : std::move(c).errors()) errors.push_back(std::move(e));
  return errors;
}

void requireValid(const NbvParameters& p) { throwIfInvalid(p.validate(), "NBV"); }

double inverseCostNormalization(const NbvParameters& p) {
  const double w_ptu = p.cost_terms == CostTerms::Original ? std::max(p.omega_pan, p.omega_tilt)
                                                           : p.omega_pan + p.omega_tilt;
  return p.omega_base + w_ptu + p.omega_rotation + p.omega_recognition;
}

double ratingNormalization(const NbvParameters& p) {
  return p.omega_utility + inverseCostNormalization(p);
}

const char* toString(Aggregation a) {
  switch (a) {
    case Aggregation::WeightedSum:
      return "weighted_sum";
    case Aggregation::MeanTimesInverseCost:
      return "mean_times_inverse_cost";
    case Aggregation::SumTimesInverseCost:
      break;
  }
  return "sum_times_inverse_cost";
}
const char* toString(CostTerms c) { return c == CostTerms::Original ? "original" : "paper"; }
const char* toString(ObjectSetSearch s) {
  return s == ObjectSetSearch::PerType ? "per_type" : "power_set";
}
const char* toString(LineReference r) { return r == LineReference::Ray ? "ray" : "optical_axis"; }
const char* toString(StopRule r) {
  return r == StopRule::RatingChange ? "rating_change" : "position_change";
}

const char* toString(SpacingRule r) { return r == SpacingRule::Doubling ? "doubling" : "original"; }

const char* toString(BoxRule r) {
  switch (r) {
    case BoxRule::HalvedExtent:
      return "halved_extent";
    case BoxRule::HalvedArea:
      return "halved_area";
    case BoxRule::Radii:
      break;
  }
  return "radii";
}

Aggregation parseAggregation(const std::string& s) {
  return parseEnum(s,
                   {Aggregation::WeightedSum, Aggregation::MeanTimesInverseCost,
                    Aggregation::SumTimesInverseCost},
                   "aggregation");
}
CostTerms parseCostTerms(const std::string& s) {
  return parseEnum(s, {CostTerms::Original, CostTerms::Paper}, "cost terms");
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

BoxRule parseBoxRule(const std::string& s) {
  return parseEnum(s, {BoxRule::Radii, BoxRule::HalvedExtent, BoxRule::HalvedArea}, "box rule");
}

}  // namespace asr::nbv
