#include "core/nbv/nbv_estimator.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/geometry/stereo_frustum.h"
#include "core/nbv/candidate_sampling.h"
#include "core/nbv/object_set.h"
#include "core/nbv/occlusion.h"
#include "core/nbv/position_rater.h"
#include "core/nbv/utility.h"
#include "core/robot/inverse_kinematics.h"

namespace asr::nbv {
namespace {

std::vector<int> maskToTypes(const std::vector<TypeScore>& scores, std::uint64_t mask) {
  std::vector<int> out;
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (mask >> i & 1u) out.push_back(scores[i].type);
  return out;
}

// Rates whole iteration steps; holds every buffer so that rating allocates only while the
// buffers grow.
class StepRater {
 public:
  StepRater(const NbvProblem& pb, const ViewIndex& index)
      : pb_(pb),
        map_(pb.inflated_map
                 ? pb.inflated_map
                 : std::make_shared<const OccupancyGrid>(pb.map.inflated(pb.params.robot_radius))),
        rater_(pb.poses, pb.target_types, index, pb.params, pb.occluders) {
    // The configuration of orientation q at floor position (0, 0); a candidate at (x, y) only
    // shifts the base by (x, y), so the IK runs once per orientation.
    for (const auto& o : rater_.orientations()) {
      const auto c = configurationForView(
          pb.params.mount, pb.params.ptu,
          reachablePivotPose(pb.params.mount, 0, 0, o.azimuth, o.tilt), pb.current.heading);
      if (!c) throw std::logic_error("a sampled orientation is not reachable");
      config_at_origin_.push_back(*c);
    }
  }

  const PositionRater& rater() const { return rater_; }

  // with_other: also find the best view of another object set than the best's.
  IterationStep rate(const std::vector<Eigen::Vector2d>& positions, double contractor,
                     double hex_radius, bool with_other = false) {
    IterationStep step;
    step.contractor = contractor;
    step.hex_radius = hex_radius;
    const std::size_t orientation_count = rater_.orientations().size();
    // Pass 1: utilities per (position, orientation, type). Contiguous chunks of positions go to
    // the threads and are joined in position order, so the result does not depend on the
    // thread count.
    const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(pb_.params.threads),
                                                      std::max<std::size_t>(1, positions.size()));
    if (chunks_.size() < threads) chunks_.resize(threads);
    auto work = [&](std::size_t c) {
      Chunk& ch = chunks_[c];
      if (ch.scratch.acc_u.empty()) ch.scratch = PositionRater::Scratch(rater_);
      ch.positions.clear();
      ch.stored.clear();
      ch.flat.clear();
      const std::size_t begin = positions.size() * c / threads;
      const std::size_t end = positions.size() * (c + 1) / threads;
      for (std::size_t p = begin; p < end; ++p) {
        const Eigen::Vector2d& xy = positions[p];
        if (map_->stateAt(xy) != CellState::Free) continue;
        if (!rater_.rate(xy, ch.scratch, ch.rating)) continue;
        const int position = static_cast<int>(ch.positions.size());
        ch.positions.push_back(xy);
        const PositionRating& r = ch.rating;
        for (std::size_t i = 0; i < r.orientations.size(); ++i) {
          const int b = r.offsets[i], e = r.offsets[i + 1];
          ch.stored.push_back(
              Stored{position, r.orientations[i], static_cast<int>(ch.flat.size()), e - b});
          ch.flat.insert(ch.flat.end(), r.scores.begin() + b, r.scores.begin() + e);
        }
      }
    };
    if (threads == 1) {
      work(0);
    } else {
      std::vector<std::thread> pool;
      for (std::size_t c = 1; c < threads; ++c) pool.emplace_back(work, c);
      work(0);
      for (auto& t : pool) t.join();
    }
    stored_.clear();
    flat_.clear();
    double u_max = 0;
    for (std::size_t c = 0; c < threads; ++c) {
      const Chunk& ch = chunks_[c];
      const int position0 = static_cast<int>(step.positions.size());
      const int offset0 = static_cast<int>(flat_.size());
      step.positions.insert(step.positions.end(), ch.positions.begin(), ch.positions.end());
      for (const Stored& s : ch.stored) {
        double u = 0;
        for (int k = s.offset; k < s.offset + s.count; ++k) u += ch.flat[k].utility_sum;
        u_max = std::max(u_max, u);
        stored_.push_back(
            Stored{position0 + s.position, s.orientation, offset0 + s.offset, s.count});
      }
      flat_.insert(flat_.end(), ch.flat.begin(), ch.flat.end());
    }
    step.candidates_rated = step.positions.size() * orientation_count;
    step.u_max = u_max;
    // Pass 2: inverse costs, best object set and reward; the first strictly best wins.
    double best_reward = 0;
    const Stored* best = nullptr;
    std::uint64_t best_mask = 0;
    // The best candidate per chosen object set, for the other set's view.
    per_set_.clear();
    for (const auto& s : stored_) {
      scores_.assign(flat_.begin() + s.offset, flat_.begin() + s.offset + s.count);
      RobotConfiguration c = config_at_origin_[s.orientation];
      c.x += step.positions[s.position].x();
      c.y += step.positions[s.position].y();
      const InverseCosts costs = movementInverseCosts(pb_.current, c, pb_.params);
      double reward = 0;
      const std::uint64_t mask = bestObjectSet(scores_, costs.weighted_movement,
                                               rater_.totalRuntime(), u_max, pb_.params, reward);
      if (!best || reward > best_reward) {
        best = &s;
        best_reward = reward;
        best_mask = mask;
      }
      if (with_other) {
        const std::uint64_t set = typeMask(mask);
        auto it = std::find_if(per_set_.begin(), per_set_.end(),
                               [set](const SetBest& b) { return b.set == set; });
        if (it == per_set_.end()) {
          per_set_.push_back(SetBest{set, reward, &s, mask});
        } else if (reward > it->reward) {
          *it = SetBest{set, reward, &s, mask};
        }
      }
    }
    if (!best) return step;
    step.found = true;
    step.best = realise(*best, best_mask, step.positions, u_max);
    const std::uint64_t best_set = typeMask(best_mask);
    const SetBest* other = nullptr;
    for (const SetBest& b : per_set_)
      if (b.set != best_set && (!other || b.reward > other->reward)) other = &b;
    if (other) {
      step.other_found = true;
      step.other = realise(*other->stored, other->mask, step.positions, u_max);
    }
    return step;
  }

 private:
  struct Stored {
    int position, orientation, offset, count;
  };
  struct SetBest {
    std::uint64_t set;  // type indices as bits
    double reward;
    const Stored* stored;
    std::uint64_t mask;  // over the candidate's scores
  };

  // A mask over scores_ as a mask over type indices (types above 63 share the last bit, which
  // only merges their sets for the other-set search).
  std::uint64_t typeMask(std::uint64_t mask) const {
    std::uint64_t set = 0;
    for (std::size_t i = 0; i < scores_.size(); ++i)
      if (mask >> i & 1u) set |= std::uint64_t{1} << std::min(scores_[i].type, 63);
    return set;
  }

  RatedView realise(const Stored& s, std::uint64_t mask,
                    const std::vector<Eigen::Vector2d>& positions, double u_max) {
    scores_.assign(flat_.begin() + s.offset, flat_.begin() + s.offset + s.count);
    const auto& o = rater_.orientations()[s.orientation];
    const Eigen::Vector2d xy = positions[s.position];
    RatedView v;
    v.X_WP = reachablePivotPose(pb_.params.mount, xy.x(), xy.y(), o.azimuth, o.tilt);
    v.configuration = config_at_origin_[s.orientation];
    v.configuration.x += xy.x();
    v.configuration.y += xy.y();
    v.costs = movementInverseCosts(pb_.current, v.configuration, pb_.params);
    v.types = maskToTypes(scores_, mask);
    v.reward = rewardOf(scores_, mask, v.costs.weighted_movement, rater_.totalRuntime(), u_max,
                        pb_.params, &v.utility, &v.recognition, &v.utility_sum);
    return v;
  }

  // One thread's share of pass 1.
  struct Chunk {
    PositionRater::Scratch scratch;
    PositionRating rating;
    std::vector<Eigen::Vector2d> positions;
    std::vector<Stored> stored;
    std::vector<TypeScore> flat;
  };
  const NbvProblem& pb_;
  std::shared_ptr<const OccupancyGrid> map_;  // inflated by the robot's radius
  PositionRater rater_;
  std::vector<RobotConfiguration> config_at_origin_;
  std::vector<Chunk> chunks_;
  std::vector<Stored> stored_;
  std::vector<TypeScore> flat_, scores_;
  std::vector<SetBest> per_set_;
};

// Half the side of the Doubling rule's box in step k >= 1 (c = 1/2^k, radius r), by box_rule.
Eigen::Vector2d boxHalfSide(const NbvParameters& p, double c, double r,
                            const Eigen::Vector2d& map_size) {
  switch (p.box_rule) {
    case BoxRule::HalvedExtent:
      return 0.5 * c * map_size;
    case BoxRule::HalvedArea:  // the area c times the map's
      return 0.5 * std::sqrt(c) * map_size;
    case BoxRule::Radii:
      break;
  }
  return Eigen::Vector2d::Constant(0.5 * p.box_radii * r);
}

Eigen::Vector2d currentPivotXY(const NbvProblem& pb) {
  return cameraPoses(pb.params.mount, pb.current).X_WP.translation().head<2>();
}

}  // namespace

NbvResult estimateNbv(const NbvProblem& pb) { return estimateNbv(pb, ViewIndex(pb.params)); }

NbvResult estimateNbv(const NbvProblem& pb, const ViewIndex& index) {
  StepRater rater(pb, index);
  const auto& p = pb.params;
  const Eigen::Vector2d map_lo = pb.map.origin(), map_hi = pb.map.origin() + pb.map.size();
  std::vector<Eigen::Vector2d> grid;
  // Step k's radius and grid around `centre`, as params.spacing_rule says; true for the last.
  const auto makeGrid = [&](int k, double c, const Eigen::Vector2d& centre, double& r) {
    if (p.spacing_rule == SpacingRule::Doubling) {
      // Radius start/2^k; step 0 covers the map, step k the box_rule's box around the previous
      // best.
      r = std::max(p.start_spacing * c, p.min_spacing);
      Eigen::Vector2d lo = map_lo, hi = map_hi;
      if (k > 0) {
        const Eigen::Vector2d half = boxHalfSide(p, c, r, pb.map.size());
        lo = (centre - half).cwiseMax(map_lo);
        hi = (centre + half).cwiseMin(map_hi);
      }
      hexGridInBox(centre, r, lo, hi, grid);
      return r <= p.min_spacing;
    }
    r = hexRadius(c, p.hex_radius, p.spacing_exponent);
    hexGrid(centre, c, p.hex_radius, p.spacing_exponent, pb.map.size(), grid);
    return false;
  };
  // Steps 1.. of Algorithm 1 after a step 0 whose best is `first.best`.
  const auto refine = [&](IterationStep first) {
    NbvResult result;
    result.candidates_rated = first.candidates_rated;
    result.found = first.found;
    result.best = first.best;
    double previous_reward = first.best.reward, c = 0.5;
    Eigen::Vector2d centre = first.best.X_WP.translation().head<2>();
    // Step 0 ends the search when it is the finest, or (rating rule, r_{-1} = 0) rates <= epsilon,
    // or (position rule, Algo. 1 lines 1 and 5: V_A = V_C) its best lies within the threshold of
    // the current pivot.
    const bool last =
        (p.spacing_rule == SpacingRule::Doubling && first.hex_radius <= p.min_spacing) ||
        (p.stop_rule == StopRule::RatingChange && std::abs(first.best.reward) <= p.epsilon) ||
        (p.stop_rule == StopRule::PositionChange &&
         (centre - currentPivotXY(pb)).norm() < p.position_threshold);
    result.steps.push_back(std::move(first));
    if (!result.found || last) return result;
    for (int k = 1; k < p.max_iterations; ++k, c *= 0.5) {
      double r = 0;
      const bool finest = makeGrid(k, c, centre, r);
      IterationStep step = rater.rate(grid, c, r);
      result.candidates_rated += step.candidates_rated;
      const bool found = step.found;
      result.steps.push_back(std::move(step));
      if (!found) break;
      const RatedView& best = result.steps.back().best;
      const Eigen::Vector2d position = best.X_WP.translation().head<2>();
      // The position rule compares consecutive steps' bests.
      const bool converged = p.stop_rule == StopRule::RatingChange
                                 ? std::abs(best.reward - previous_reward) <= p.epsilon
                                 : (position - centre).norm() < p.position_threshold;
      result.best = best;
      previous_reward = best.reward;
      centre = position;
      if (converged || finest) break;
    }
    return result;
  };
  double r0 = 0;
  makeGrid(0, 1.0, currentPivotXY(pb), r0);
  IterationStep step0 = rater.rate(grid, 1.0, r0, p.refine_other_set);
  if (!step0.found) {
    NbvResult none;
    none.candidates_rated = step0.candidates_rated;
    none.steps.push_back(std::move(step0));
    return none;
  }
  if (!(p.refine_other_set && step0.other_found)) return refine(std::move(step0));
  IterationStep other0 = step0;
  other0.best = step0.other;
  other0.candidates_rated = 0;  // step 0 is counted once
  NbvResult a = refine(std::move(step0));
  NbvResult b = refine(std::move(other0));
  // The two searches' rewards have their own steps' U_max: compare under the larger.
  const double u_max = std::max(a.steps.back().u_max, b.steps.back().u_max);
  const bool b_wins =
      rateView(pb, b.best.X_WP, u_max).reward > rateView(pb, a.best.X_WP, u_max).reward;
  NbvResult& winner = b_wins ? b : a;
  winner.candidates_rated = a.candidates_rated + b.candidates_rated;
  return std::move(winner);
}

NbvResult exhaustiveNbv(const NbvProblem& pb, double hex_radius) {
  return exhaustiveNbv(pb, hex_radius, ViewIndex(pb.params));
}

NbvResult exhaustiveNbv(const NbvProblem& pb, double hex_radius, const ViewIndex& index) {
  if (!std::isfinite(hex_radius) || hex_radius <= 0)
    throw std::invalid_argument("exhaustive hexagon radius must be > 0");
  StepRater rater(pb, index);
  std::vector<Eigen::Vector2d> lattice;
  hexLatticeOver(currentPivotXY(pb), hex_radius, pb.map.origin(), pb.map.origin() + pb.map.size(),
                 lattice);
  NbvResult result;
  result.steps.push_back(rater.rate(lattice, 0.0, hex_radius));
  result.found = result.steps.back().found;
  result.best = result.steps.back().best;
  result.candidates_rated = result.steps.back().candidates_rated;
  return result;
}

RatedView rateView(const NbvProblem& pb, const Pose3& X_WP, double u_max) {
  const auto& p = pb.params;
  requireValid(p);
  const auto config = configurationForView(p.mount, p.ptu, X_WP, pb.current.heading);
  if (!config) throw std::invalid_argument("the view cannot be realised by the robot");
  const StereoFrustum frustum(X_WP, p.mount.stereo_baseline, p.frustum);
  const Eigen::Vector3d camera = X_WP.translation();
  const Eigen::Vector3d axis = X_WP.linear().col(0);
  const int types = static_cast<int>(pb.poses.types().size());
  std::vector<std::uint8_t> target(types, pb.target_types.empty() ? 1 : 0);
  for (int t : pb.target_types) target.at(t) = 1;
  std::vector<double> u(types, 0.0);
  std::vector<int> n(types, 0);
  std::vector<std::uint8_t> has_pose(types, 0);
  for (const auto& pose : pb.poses.poses()) {
    if (!target[pose.type]) continue;
    if (!pose.lines_W.empty() && pose.activeCount() == 0) continue;
    has_pose[pose.type] = 1;
    const Eigen::Vector3d x_p = pose.X_WB.translation();
    if (!frustum.contains(x_p, p.stereo_mode)) continue;
    ++n[pose.type];
    if (hiddenBy(pb.occluders, camera, x_p)) continue;
    u[pose.type] += poseUtility(camera, axis, x_p, pose.lines_W, pose.active, p);
  }
  double total_runtime = 0, u_all = 0;
  std::vector<TypeScore> scores;
  for (int t = 0; t < types; ++t) {
    if (has_pose[t]) total_runtime += pb.poses.types()[t].detection_runtime_s;
    if (u[t] > 0) {
      scores.push_back(TypeScore{t, u[t], n[t], pb.poses.types()[t].detection_runtime_s});
      u_all += u[t];
    }
  }
  RatedView v;
  v.X_WP = X_WP;
  v.configuration = *config;
  v.costs = movementInverseCosts(pb.current, *config, p);
  // A view outside the step that set u_max (an aimed view) may hold more utility than any of
  // its candidates; it joins the comparison, so U / U_max <= 1 and r <= 1 stay true.
  const double norm = std::max(u_max, u_all);
  if (scores.empty()) return v;
  const ObjectSetChoice choice =
      chooseObjectSet(scores, v.costs.weighted_movement, total_runtime, norm, p);
  v.types = choice.types;
  v.utility = choice.utility;
  v.utility_sum = choice.utility_sum;
  v.recognition = choice.recognition;
  v.reward = choice.reward;
  return v;
}

}  // namespace asr::nbv
