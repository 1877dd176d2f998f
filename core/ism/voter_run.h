#pragma once
// A cast vote as the bin search reads it (Candidate), its back-projection test against an origin
// (docs/original-system.md, ISM bin search, step 3; paper Sec. IV-C), and bounds over runs of one
// voter's votes that let an origin reject them all at once (VoterRun). Internal to the recogniser.

#include <algorithm>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/ism/rater.h"

namespace asr::ism::detail {

// Slack (metres) of the culling tests on groups of votes (VoterRun); far above the rounding
// errors by which they differ from the exact per-vote tests, so they never reject a vote that
// would be accepted.
inline constexpr double kCullMargin = 1e-6;

// The highest rating a vote of source weight w can get: w with SimpleRater, (w - 1) + 1 with
// APORater (its scores are at most 1; computed as the rater adds, so it holds after rounding).
inline double topRating(double w, bool simple) { return simple ? w : w - 1.0 + 1.0; }

// A neighbourhood vote as the bin search scans it: what the first tests read, and where the rest
// is (its voter's pose, and d_FO and q_FO of its compiled vote, which only the votes that pass
// the sphere test need).
struct Candidate {
  Eigen::Vector3d p;  // voted reference position
  double weight = 1.0;
  double top = 1.0;  // the highest rating this vote can get (topRating)
  int voter = -1;
  int pos = 0;    // position in the neighbourhood's scan order, which decides ties
  int vote = -1;  // index into CompiledIsm::votes
};

// The back-projection test of one vote against an origin: the vote's source, seen from the
// origin through the vote, must lie within the rater's distance and orientation bounds. Returns
// the vote's rating, or nothing when it is not accepted (APORater ratings can be negative, so no
// sentinel value).
// `src_p`, `src_q` are the pose of the candidate's voter, `d_FO`, `q_FO` from its compiled vote.
inline std::optional<double> backProjectionRating(
    const Candidate& cand, const Eigen::Vector3d& d_FO, const Eigen::Quaterniond& q_FO,
    const Eigen::Vector3d& src_p, const Eigen::Quaterniond& src_q, const Eigen::Vector3d& origin_p,
    const Eigen::Quaterniond& origin_q, const Eigen::Matrix3d& R_origin, double r2,
    const Rater& rater, bool simple) {
  if ((cand.p - origin_p).squaredNorm() > r2) return std::nullopt;
  const double d2 = (origin_p + R_origin * d_FO - src_p).squaredNorm();
  if (!rater.acceptsDistanceSquared(d2)) return std::nullopt;
  const Eigen::Quaterniond q_expected = origin_q * q_FO;
  if (!rater.acceptsAbsDot(std::abs(q_expected.dot(src_q)))) return std::nullopt;
  const double angle = simple ? 0.0 : q_expected.angularDistance(src_q);
  return rater.rate(cand.weight, d2, angle);
}

// Candidates of one voter with bounds that let an origin reject them all at once: a voter's run
// in a neighbourhood, the group of its votes in one bin, or a chunk of consecutive votes of a
// group (CastVotes::grouped_cands[begin, end)).
struct VoterRun {
  int begin = 0;
  int end = 0;
  int member = -1;
  double top = 0;      // topRating of the voter's weight
  int first_pos = 0;   // the smallest scan position among them
  Eigen::Vector3d lo;  // bounding box of their voted reference positions
  Eigen::Vector3d hi;
  Eigen::Vector3d src_p;  // the voter's position
  double rho_min = 0;     // range of their vote radii |d_FO|
  double rho_max = 0;
  // a run: its chunks are listed in run_chunks[previous run's chunk_end, chunk_end)
  int chunk_end = 0;
  Eigen::Vector3d d_lo;  // bounding box of their offsets d_FO
  Eigen::Vector3d d_hi;
  double dist_lo2 = 0;  // squared range of source distances from an origin that may pass (finish)
  double dist_hi2 = 0;

  // Widens the bounds to cover `other`'s candidates too.
  void merge(const VoterRun& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
    rho_min = std::min(rho_min, other.rho_min);
    rho_max = std::max(rho_max, other.rho_max);
    d_lo = d_lo.cwiseMin(other.d_lo);
    d_hi = d_hi.cwiseMax(other.d_hi);
  }

  // Widens the bounds to cover a candidate voting for p with offset d_FO of radius rho.
  void extend(const Eigen::Vector3d& p, const Eigen::Vector3d& d_FO, double rho) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    rho_min = std::min(rho_min, rho);
    rho_max = std::max(rho_max, rho);
    d_lo = d_lo.cwiseMin(d_FO);
    d_hi = d_hi.cwiseMax(d_FO);
  }

  // Whether some candidate's voted position may lie within r of some point of the box
  // [box_lo, box_hi] (r_cull2 as in mayAccept).
  bool mayReach(const Eigen::Vector3d& box_lo, const Eigen::Vector3d& box_hi,
                double r_cull2) const {
    const Eigen::Array3d gap = (lo - box_hi).array().max((box_lo - hi).array()).max(0.0);
    return gap.matrix().squaredNorm() <= r_cull2;
  }

  // Sets the squared distance range for the tolerance r = √3/2·b once the radii are known: by
  // the triangle inequality the source's distance from an accepting origin differs from some vote
  // radius by at most r.
  void finish(double r) {
    const double dist_hi = rho_max + r + kCullMargin;
    const double dist_lo = rho_min - r - kCullMargin;
    dist_hi2 = dist_hi * dist_hi;
    dist_lo2 = dist_lo > 0 ? dist_lo * dist_lo : -1.0;
  }

  // Whether some candidate may pass the sphere test and the back-projection distance test of an
  // origin at p (r_cull2 = (r + kCullMargin)²): its box of voted positions must come within r of
  // p, and the source's distance from p must lie in the range of finish(). Squared distances
  // differ from the squares of the exact ones by rounding only, far below the margin.
  bool mayAccept(const Eigen::Vector3d& p, double r_cull2) const {
    const Eigen::Array3d gap = (lo - p).array().max((p - hi).array()).max(0.0);
    if (gap.matrix().squaredNorm() > r_cull2) return false;
    const double d2 = (src_p - p).squaredNorm();
    return d2 <= dist_hi2 && d2 >= dist_lo2;
  }

  // Whether some candidate's offset d_FO may lie within r of `offset`, the voter's position in
  // the frame of the origin (R_origin^T (src_p - p)): the back-projection distance
  // |p + R_origin d_FO - src_p| equals |d_FO - offset| up to rounding, which the margin covers.
  bool mayMatchOffset(const Eigen::Vector3d& offset, double r_cull2) const {
    const Eigen::Array3d gap = (d_lo - offset).array().max((offset - d_hi).array()).max(0.0);
    return gap.matrix().squaredNorm() <= r_cull2;
  }
};

}  // namespace asr::ism::detail
