#pragma once
// Every parameter of the next-best-view estimation (paper Sec. VI-B, VI-C; defaults from the
// original system, asr-ros/asr_next_best_view: its space and unit-sphere samplers, rating module
// and robot model). Metres, radians, seconds.

#include <string>

#include "core/common/parameter_check.h"
#include "core/geometry/angles.h"
#include "core/geometry/frustum.h"
#include "core/geometry/stereo_frustum.h"
#include "core/robot/robot_description.h"

namespace asr::nbv {

// How utility and inverse cost combine into the reward of (object set, view).
enum class Aggregation {
  // Original system (asr_next_best_view, rating/impl/DefaultRatingModule.cpp):
  // r = (w_U U(V,T)/U_max + C(V,T)) / N, U = sum of per-type utility sums, U_max = the largest
  // U(V, all types) of the iteration step.
  WeightedSum,
  // Paper, Algo. 2 line 9: r = mean utility over the culled poses x normalised inverse cost.
  // The mean of a union never exceeds its best type's mean, so one type always wins.
  MeanTimesInverseCost,
  // Paper, Algo. 2 line 9, with the original's utility normalisation: r = (U(V,T) / U_max) x
  // normalised inverse cost, U_max as for WeightedSum. Searching two types in one view adds
  // their utilities, so it can win (Sec. VII-B; docs/nbv.md, "Choosing the aggregation").
  SumTimesInverseCost,
};

// The movement terms of the inverse cost (Algo. 3 lines 2-3).
enum class CostTerms {
  // Original system (docs/original-system.md, NBV inverse costs): the PTU term is the slower
  // axis's; the rotation term adds the turn to the driving direction and the turn to the goal.
  Original,
  // Paper, Algo. 3: i_p = w_pan (1 - |dpan|/span) + w_tilt (1 - |dtilt|/span);
  // i_n = w_R (1 - |dheading| / 2pi), the heading change alone.
  Paper,
};

// How the best object set of one view is found (Algo. 2 line 7).
enum class ObjectSetSearch { PerType, PowerSet };

// The direction a line of sight is compared with. Lines of sight point from the object towards
// a camera that can detect it (docs/scenario-format.md), so the paper's angle to the view
// direction x(V) becomes the angle to -x(V) (OpticalAxis); the original system uses the ray
// from the pose to the camera (Ray), which is what the simulated detector checks.
enum class LineReference { Ray, OpticalAxis };

// When Algorithm 1 stops: the original's rating change <= epsilon, or the paper's best position
// moving less than position_threshold (checked from step 1 on, against the previous step's best).
enum class StopRule { RatingChange, PositionChange };

// How the hexagon grids of Algorithm 1 shrink from step to step.
enum class SpacingRule {
  // Paper (Sec. VI-C, Algo. 1 line 5): step k has radius start_spacing / 2^k (doubled
  // resolution e); step 0 covers the whole map, step k a box (box_rule) centred on the best view
  // so far. The step whose radius reaches min_spacing is the last.
  Doubling,
  // Original system (asr_next_best_view, NextBestViewCalculator.cpp):
  // r = c^spacing_exponent * hex_radius with c = 1/2^k and a span from the map size times c.
  Original,
};

// The box of the Doubling rule's step k >= 1, centred on the previous step's best position.
enum class BoxRule {
  // Ours: side box_radii * r_k, about 28 positions per step whatever the map (docs/nbv.md).
  Radii,
  // Side (grid size) / 2^k: the extent halves, so the area quarters and the count stays.
  HalvedExtent,
  // Paper Sec. VI-C, "doubled resolution e and halved area": side (grid size) / sqrt(2)^k. With
  // the radius halved as well, the positions per step double.
  HalvedArea,
};

// The estimator's settings: the `nbv:` section of a scenario (parameters.nbv) and of an NBV
// problem file, read and written by sim/io/yaml/parameter_yaml. The scenario holds this struct.
struct NbvSettings {
  // ---- candidate generation (Algo. 1 line 1, Algo. 2 line 1) ----
  int sphere_samples = 384;  // golden-angle spiral orientations
  SpacingRule spacing_rule = SpacingRule::Doubling;
  double start_spacing = 0.5;       // m, Doubling: hexagon radius of step 0
  double min_spacing = 0.0625;      // m, Doubling: the finest radius (last step)
  double hex_radius = 0.15;         // m, Original: hexagon radius R at c = 1
  double spacing_exponent = 0.382;  // Original: hexagon radius r = c^exponent * R
  // Doubling, steps k >= 1: how the box around the previous best shrinks; for Radii, its side
  // in multiples of the step's radius r_k (6: +-3 r_k = +-1.5 r_{k-1}, about 28 positions).
  BoxRule box_rule = BoxRule::Radii;
  double box_radii = 6;
  // ---- iteration (Algo. 1) ----
  StopRule stop_rule = StopRule::PositionChange;
  double epsilon = 0.01;  // reward change that stops the iteration
  // m, best-position move that stops it (Algo. 1 line 6; step 0 against the current pivot,
  // line 1's V_A = V_C). 0 (never) by default: on a Doubling grid the best either stays at the
  // centre or moves >= r_k / 2, so a small threshold stops at the first step whose centre stays
  // best, however coarse (docs/nbv.md).
  double position_threshold = 0;
  int max_iterations = 20;
  // Also refine, from step 1 on, step 0's best view of another object set than its best's, and
  // return the better of the two searches (a departure from Algo. 1, docs/nbv.md): step 0's
  // coarse grid can rate a basin low whose refined view is the better one (C1's pair).
  bool refine_other_set = true;

  // ---- utility (Sec. VI-C) ----
  double normal_angle_threshold = kPi / 4;  // rad, un's max angle to a line of sight
  double update_angle_threshold = kPi / 4;  // rad, updateSet's deactivation angle
  LineReference line_reference = LineReference::Ray;
  bool use_side_utility = true;               // ua
  bool use_proximity_utility = true;          // ud
  bool use_orientation_utility = true;        // un
  StereoMode stereo_mode = StereoMode::Both;  // a pose counts when both cameras see it

  // ---- inverse cost and reward (Algo. 2 line 9, Algo. 3) ----
  double omega_utility = 60, omega_pan = 1, omega_tilt = 1, omega_rotation = 10, omega_base = 135,
         omega_recognition = 10;
  // m, Gaussian of the base distance term. Not the original's 2 m: that term is flat beyond
  // about 4 m, so across a C2-sized room the weight-10 rotation and recognition terms decide
  // and searching two objects loses (docs/nbv.md, "The distance term's width").
  double sigma_base = 4.0;
  // The paper's product with the original's normalised sum: the only form under which one view
  // can search several objects and the reward stays the paper's (docs/nbv.md, "Choosing the
  // aggregation").
  Aggregation aggregation = Aggregation::SumTimesInverseCost;
  // The original's terms: they price the turn to the driving direction, which the simulated
  // (and the real) robot makes (docs/nbv.md, "Cost terms").
  CostTerms cost_terms = CostTerms::Original;
  ObjectSetSearch object_set_search = ObjectSetSearch::PerType;

  // ---- where the robot may stand ----
  // m, views keep this beyond the robot's footprint radius, as the original's costmap threshold
  // did (about 9 cm beyond the inscribed radius), so navigation can still reach
  // them. Scenario only: a problem file gives the inflated radius (robot.radius) directly.
  double clearance = 0.1;

  // ---- execution ----
  // Threads rating one step's positions; the result is the same bit for bit for any count.
  int threads = 1;

  // Every bad field, keyed by its name in the `nbv:` section; empty when valid.
  ParameterErrors validate() const;
};

// What one NBV estimation runs with: the settings and the parts of the robot it needs. The
// hardware fields are not a second description of the robot: they are taken from the robot
// (NbvParameters(settings, robot)) when a run starts, or read from a problem file's `robot:`.
struct NbvParameters : NbvSettings {
  FrustumParams frustum;       // per camera: 30 x 20 deg, 0.4 .. 1.5 m
  PanTiltUnit ptu;             // pan +-20 deg, tilt -45 .. 25 deg
  CameraMount mount;           // with the stereo baseline
  double robot_radius = 0.35;  // m, inflation of the occupancy grid

  NbvParameters() = default;
  // The robot's frustum, PTU and mount; robot_radius = robot.radius + settings.clearance.
  NbvParameters(const NbvSettings& settings, const Robot& robot);

  // The settings' errors under "nbv." and the hardware's under "robot." (the keys of an NBV
  // problem file, docs/nbv.md); empty when valid.
  ParameterErrors validate() const;
};

// Throws std::invalid_argument listing every bad field: the estimator's guard for parameters
// that did not come through a loader.
void requireValid(const NbvParameters& p);

// The normalisation N of the weighted-sum reward: the largest value its numerator can take,
// w_U + inverseCostNormalization (216 with the defaults; the original's uninitialised w_PTU
// made it 214).
double ratingNormalization(const NbvParameters& p);

// The largest inverse cost, w_B + w_PTU + w_R + w_Rec with w_PTU = max(w_pan, w_tilt) for the
// original's terms and w_pan + w_tilt for the paper's: divides Algo. 3's inverse cost into
// [0, 1] for the product rewards.
double inverseCostNormalization(const NbvParameters& p);

const char* toString(Aggregation a);
const char* toString(CostTerms c);
const char* toString(ObjectSetSearch s);
const char* toString(LineReference r);
const char* toString(StopRule r);
const char* toString(SpacingRule r);
const char* toString(BoxRule r);
// Inverses of toString; throw std::invalid_argument listing the accepted names.
Aggregation parseAggregation(const std::string& s);
CostTerms parseCostTerms(const std::string& s);
ObjectSetSearch parseObjectSetSearch(const std::string& s);
LineReference parseLineReference(const std::string& s);
StopRule parseStopRule(const std::string& s);
SpacingRule parseSpacingRule(const std::string& s);
BoxRule parseBoxRule(const std::string& s);

}  // namespace asr::nbv
