#include "core/ism/recognizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/ism/compiled_model.h"
#include "core/ism/voting_space.h"

namespace asr::ism {
namespace {

using detail::CompiledIsm;
using detail::CompiledMember;
using detail::CompiledTree;
using detail::CompiledVote;
using detail::compileTree;
using detail::nearlyEqual;

// A bin stops searching once a result reaches this confidence (ism-original.md 4.4, step 5).
constexpr double kFullConfidence = 1.0 - 1e-6;
// Slack (metres) of the culling tests on groups of votes (VoterRun); far above the rounding
// errors by which they differ from the exact per-vote tests, so they never reject a vote that
// would be accepted.
constexpr double kCullMargin = 1e-6;
// The most votes in one chunk of a voter's run: consecutive votes of a voter come from
// neighbouring time steps and one bin, so short chunks have tight bounds.
constexpr int kChunkLength = 8;
// A bin whose origins times neighbourhood votes stay below this is searched by a direct scan of
// its neighbourhood; above it, joining the bins' voter groups into runs (VoterRun) pays off. Both
// give the same result; with the groups built once per ISM, 0-5,000 ran alike on story_1 (the
// per-neighbourhood regrouping of before needed 100,000).
constexpr double kDirectScanWork = 5000;

// The highest rating a vote of source weight w can get: w with SimpleRater, (w - 1) + 1 with
// APORater (its scores are at most 1; computed as the rater adds, so it holds after rounding).
double topRating(double w, bool simple) { return simple ? w : w - 1.0 + 1.0; }

// An object voting in one ISM: a real input object or a result of a child ISM (4.6).
struct Voter {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  Eigen::Matrix3d R;
  double weight = 1.0;
  int member = -1;
  int input = -1;   // index into the input, or -1
  int result = -1;  // index into the child ISM's results, or -1
};

// What the scans of a neighbourhood read first of each vote: where it votes, its member and weight.
struct ScanVote {
  Eigen::Vector3d p;  // voted reference position
  double weight = 1.0;
  int member = -1;
};

// A neighbourhood vote with just what the back-projection test reads, for a compact scan.
struct Candidate {
  Eigen::Vector3d p;  // voted reference position
  Eigen::Vector3d d_FO;
  Eigen::Vector3d src_p;
  Eigen::Quaterniond q_FO;
  Eigen::Quaterniond src_q;
  double weight = 1.0;
  double top = 1.0;  // the highest rating this vote can get (topRating)
  int voter = -1;
  int pos = 0;  // position in the neighbourhood's scan order, which decides ties
};

// The back-projection test of one vote against an origin (4.4 step 3, Sec. IV-C): the vote's
// source, seen from the origin through the vote, must lie within the rater's distance and
// orientation bounds. Returns the vote's rating, or nothing when it is not accepted (APORater
// ratings can be negative, so no sentinel value).
std::optional<double> backProjectionRating(const Candidate& cand, const Eigen::Vector3d& origin_p,
                                           const Eigen::Quaterniond& origin_q,
                                           const Eigen::Matrix3d& R_origin, double r2,
                                           const Rater& rater, bool simple) {
  if ((cand.p - origin_p).squaredNorm() > r2) return std::nullopt;
  const double d2 = (origin_p + R_origin * cand.d_FO - cand.src_p).squaredNorm();
  if (!rater.acceptsDistanceSquared(d2)) return std::nullopt;
  const Eigen::Quaterniond q_expected = origin_q * cand.q_FO;
  if (!rater.acceptsAbsDot(std::abs(q_expected.dot(cand.src_q)))) return std::nullopt;
  const double angle = simple ? 0.0 : q_expected.angularDistance(cand.src_q);
  return rater.rate(cand.weight, d2, angle);
}

// Candidates of one voter with bounds that let an origin reject them all at once: a voter's run
// in a neighbourhood, the group of its votes in one bin, or a chunk of consecutive votes of a
// group (grouped_cands[begin, end)).
struct VoterRun {
  int begin = 0;
  int end = 0;
  int member = -1;
  double top = 0;     // topRating of the voter's weight
  int first_pos = 0;  // the smallest scan position among them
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

// A cast vote's source weight and its index in cast order, for the origin-order sort.
struct ByWeight {
  double weight;
  int cast;
};

// The votes of one voter in one bin (BinGroup::bounds), cut into chunks.
struct BinGroup {
  int voter = -1;
  int chunk_begin = 0;  // its chunks are chunks[chunk_begin, chunk_end)
  int chunk_end = 0;
  VoterRun bounds;  // of all its votes
};

// The large per-ISM arrays of evaluateIsm, kept per thread between calls: an ISM of a story_1
// tree casts up to ~40,000 votes, and fresh arrays of that size cost more in page faults and
// construction than in use. Sizes only grow; evaluateIsm uses the first n elements.
struct Scratch {
  std::vector<Eigen::Vector3d> cast_p;
  std::vector<int> cast_voter;
  std::vector<int> cast_vote;
  std::vector<ByWeight> by_weight;
  std::vector<int> order;
  std::vector<Eigen::Vector3d> ordered_p;
  std::vector<ScanVote> scan;
  std::vector<Candidate> scan_cands;
  std::vector<Eigen::Quaterniond> scan_q;
  std::vector<char> scan_self;
  std::vector<double> scan_x;
  std::vector<double> scan_y;
  std::vector<double> scan_z;
  std::vector<int> near;
  std::vector<double> bin_cap;
  std::vector<Eigen::Vector3d> bin_lo;
  std::vector<Eigen::Vector3d> bin_hi;
  std::vector<Candidate> grouped_cands;
  std::vector<VoterRun> chunks;
  std::vector<BinGroup> groups;
  std::vector<int> nb_groups;
  std::vector<int> run_groups;
  std::vector<VoterRun> runs;
  std::vector<int> run_chunks;
  VotingSpace space{1.0};
};

template <class T>
std::vector<T>& atLeast(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
  return v;
}

Scratch& threadScratch() {
  static thread_local Scratch scratch;
  return scratch;
}

struct Result {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  double confidence = 0;
  double weight = 0;        // unnormalised score: sum of the matched (rated) weights
  std::vector<int> leaves;  // matched input objects, sorted, distinct
};

}  // namespace

struct Recognizer::Impl {
  RecognitionParams params;
  Rater rater;
  std::vector<CompiledTree> trees;

  Impl(const SceneModelSet& models, const RecognitionParams& p);
  std::vector<Result> evaluateIsm(const CompiledIsm& ism, const std::vector<Observation>& input,
                                  const std::vector<Eigen::Quaterniond>& input_q,
                                  const std::vector<std::vector<Result>>& results,
                                  int& voted_poses) const;
};

namespace {

std::vector<int> mergeSorted(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

Recognizer::Impl::Impl(const SceneModelSet& models, const RecognitionParams& p)
    : params(p), rater(p.rater, p.sensitivity, p.max_angle_deviation) {
  for (const IsmTree& tree : models.scenes) trees.push_back(compileTree(models, tree));
}

std::vector<Result> Recognizer::Impl::evaluateIsm(const CompiledIsm& ism,
                                                  const std::vector<Observation>& input,
                                                  const std::vector<Eigen::Quaterniond>& input_q,
                                                  const std::vector<std::vector<Result>>& results,
                                                  int& voted_poses) const {
  // the voters in the original's order: input objects as given, then the results of the child
  // ISMs (4.6), child by child in name order, each in grid order
  std::vector<Voter> voters;
  for (int i = 0; i < static_cast<int>(input.size()); ++i) {
    for (int m = 0; m < static_cast<int>(ism.members.size()); ++m) {
      const CompiledMember& member = ism.members[m];
      if (member.child >= 0 || input[i].type != member.key.type ||
          input[i].instance != member.key.instance)
        continue;
      voters.push_back(Voter{input[i].X_WO.translation(), input_q[i], input_q[i].toRotationMatrix(),
                             input[i].weight, m, i, -1});
    }
  }
  std::vector<int> by_rank(ism.members.size());
  for (int m = 0; m < static_cast<int>(ism.members.size()); ++m) by_rank[ism.members[m].rank] = m;
  for (const int m : by_rank) {
    const CompiledMember& member = ism.members[m];
    if (member.child < 0) continue;
    const std::vector<Result>& child_results = results[member.child];
    for (int r = 0; r < static_cast<int>(child_results.size()); ++r) {
      const Result& res = child_results[r];
      voters.push_back(Voter{res.p, res.q, res.q.toRotationMatrix(), res.weight, m, -1, r});
    }
  }
  if (voters.empty()) return {};

  // every voter casts every vote of its member (Sec. IV-A: T_F = T * T_oF), voter by voter
  int n_voted = 0;
  for (const Voter& voter : voters) n_voted += ism.members[voter.member].vote_count;
  Scratch& scratch = threadScratch();
  std::vector<Eigen::Vector3d>& cast_p = atLeast(scratch.cast_p, n_voted);
  std::vector<int>& cast_voter = atLeast(scratch.cast_voter, n_voted);
  std::vector<int>& cast_vote = atLeast(scratch.cast_vote, n_voted);  // index into ism.votes
  {
    int i = 0;
    for (int v = 0; v < static_cast<int>(voters.size()); ++v) {
      const Voter& voter = voters[v];
      const CompiledMember& member = ism.members[voter.member];
      for (int k = member.vote_begin; k < member.vote_begin + member.vote_count; ++k, ++i) {
        cast_p[i] = voter.p + voter.R * ism.votes[k].d_OF;
        cast_voter[i] = v;
        cast_vote[i] = k;
      }
    }
  }
  voted_poses += n_voted;
  const bool simple = rater.type() == RaterType::Simple;
  const double r2 = rater.maxDistanceSquared();
  const double r_max = std::sqrt(r2);  // √3/2·b
  const double r_cull2 = (r_max + kCullMargin) * (r_max + kCullMargin);

  // the order in which a bin tries origins: by voter key, within a key by descending weight.
  // Equal weights keep the order that the original's unstable std::sort by weight leaves
  // (libstdc++), which decides which of equally good origins becomes a sub-ISM's reference pose
  // and so the votes of its parent; the golden parity test depends on it.
  // std::sort's permutation depends only on the outcomes of its comparisons, so sorting compact
  // (weight, index) pairs by weight yields the one the original's sort of vote records does; the
  // stable sort by rank that follows is a counting sort.
  std::vector<ByWeight>& by_weight = scratch.by_weight;
  by_weight.clear();
  for (int i = 0; i < n_voted; ++i) by_weight.push_back({voters[cast_voter[i]].weight, i});
  std::sort(by_weight.begin(), by_weight.end(),
            [](const ByWeight& a, const ByWeight& b) { return a.weight > b.weight; });
  std::vector<int>& order = atLeast(scratch.order, n_voted);
  {
    std::vector<int> rank_start(ism.members.size() + 1, 0);
    for (const ByWeight& e : by_weight) {
      ++rank_start[ism.members[voters[cast_voter[e.cast]].member].rank + 1];
    }
    for (std::size_t r = 1; r < rank_start.size(); ++r) rank_start[r] += rank_start[r - 1];
    for (const ByWeight& e : by_weight) {
      order[rank_start[ism.members[voters[cast_voter[e.cast]].member].rank]++] = e.cast;
    }
  }
  std::vector<Eigen::Vector3d>& ordered_p = scratch.ordered_p;
  ordered_p.clear();
  for (int i = 0; i < n_voted; ++i) ordered_p.push_back(cast_p[order[i]]);
  VotingSpace& space = scratch.space;
  if (space.binSize() != params.sensitivity) space = VotingSpace(params.sensitivity);
  space.assign(ordered_p);

  // The votes in scan order: bins ascending by (x, y, z), within a bin in the origin order above.
  // A 3x3x3 neighbourhood read bin by bin (dx, dy, dz ascending) visits its votes in this order,
  // so a bin's votes are one range of these arrays and a neighbourhood is nine ranges (the three
  // bins along z are adjacent in the order). Positions in it decide ties like the original's scan.
  const std::vector<VotingSpace::Bin>& bins = space.bins();
  const int n_members = static_cast<int>(ism.members.size());
  // hot part: read for every neighbourhood vote
  std::vector<ScanVote>& scan = atLeast(scratch.scan, n_voted);
  // what the back-projection test reads
  std::vector<Candidate>& scan_cands = atLeast(scratch.scan_cands, n_voted);
  // voted reference orientation (origins)
  std::vector<Eigen::Quaterniond>& scan_q = atLeast(scratch.scan_q, n_voted);
  std::vector<char>& scan_self = atLeast(scratch.scan_self, n_voted);  // self-vote flag
  // the voted positions once more, coordinate by coordinate, for the direct scan's first pass
  std::vector<double>& scan_x = atLeast(scratch.scan_x, n_voted);
  std::vector<double>& scan_y = atLeast(scratch.scan_y, n_voted);
  std::vector<double>& scan_z = atLeast(scratch.scan_z, n_voted);
  std::vector<int> bin_start(bins.size() + 1);
  // per bin and member the highest rating one of its votes can get (0 when none)
  std::vector<double>& bin_cap = scratch.bin_cap;
  bin_cap.assign(bins.size() * n_members, 0.0);
  for (int b = 0; b < static_cast<int>(bins.size()); ++b) {
    bin_start[b] = bins[b].begin;
    for (int s = bins[b].begin; s < bins[b].end; ++s) {
      const int c = order[space.items()[s]];
      const Voter& voter = voters[cast_voter[c]];
      const CompiledVote& vote = ism.votes[cast_vote[c]];
      const double top = topRating(voter.weight, simple);
      scan[s] = ScanVote{cast_p[c], voter.weight, voter.member};
      scan_x[s] = cast_p[c].x();
      scan_y[s] = cast_p[c].y();
      scan_z[s] = cast_p[c].z();
      scan_cands[s] = Candidate{cast_p[c], vote.d_FO, voter.p, vote.q_FO, voter.q, voter.weight,
                                top, cast_voter[c], s};
      scan_q[s] = voter.q * vote.q_OF;
      scan_self[s] = vote.self_vote ? 1 : 0;
      double& cap = bin_cap[static_cast<std::size_t>(b) * n_members + voter.member];
      cap = std::max(cap, top);
    }
  }
  bin_start[bins.size()] = n_voted;
  // per bin the box of its voted positions, which are also its origins
  std::vector<Eigen::Vector3d>& bin_lo = scratch.bin_lo;
  std::vector<Eigen::Vector3d>& bin_hi = scratch.bin_hi;
  bin_lo.clear();
  bin_hi.clear();
  for (int b = 0; b < static_cast<int>(bins.size()); ++b) {
    bin_lo.push_back(scan[bin_start[b]].p);
    bin_hi.push_back(scan[bin_start[b]].p);
    for (int s = bin_start[b] + 1; s < bin_start[b + 1]; ++s) {
      bin_lo.back() = bin_lo.back().cwiseMin(scan[s].p);
      bin_hi.back() = bin_hi.back().cwiseMax(scan[s].p);
    }
  }

  // Every bin's votes grouped by voter (voters in order of their first vote, scan order within a
  // group), each group cut into chunks of at most kChunkLength consecutive votes, with bounds that
  // let an origin reject a chunk at once (VoterRun). Built once and shared by the 27
  // neighbourhoods a bin belongs to; a neighbourhood joins its voters' groups into runs.
  // The candidates bin by bin, group by group:
  std::vector<Candidate>& grouped_cands = atLeast(scratch.grouped_cands, n_voted);
  std::vector<VoterRun>& chunks = scratch.chunks;
  std::vector<BinGroup>& groups = scratch.groups;
  chunks.clear();
  groups.clear();
  std::vector<int> bin_group_start(bins.size() + 1);
  std::vector<int> first_pos(voters.size(), -1);  // per voter, -1 outside the current bin
  std::vector<int> run_size(voters.size());
  std::vector<int> run_fill(voters.size());
  std::vector<int> seen;
  {
    const auto extend = [](VoterRun& run, const Candidate& c, double rho) {
      run.lo = run.lo.cwiseMin(c.p);
      run.hi = run.hi.cwiseMax(c.p);
      run.rho_min = std::min(run.rho_min, rho);
      run.rho_max = std::max(run.rho_max, rho);
      run.d_lo = run.d_lo.cwiseMin(c.d_FO);
      run.d_hi = run.d_hi.cwiseMax(c.d_FO);
    };
    int fill = 0;
    for (int b = 0; b < static_cast<int>(bins.size()); ++b) {
      bin_group_start[b] = static_cast<int>(groups.size());
      seen.clear();
      for (int s = bin_start[b]; s < bin_start[b + 1]; ++s) {
        const int v = scan_cands[s].voter;
        if (first_pos[v] < 0) {
          first_pos[v] = s;
          run_size[v] = 0;
          seen.push_back(v);
        }
        ++run_size[v];
      }
      for (const int v : seen) {
        run_fill[v] = fill;
        fill += run_size[v];
      }
      for (int s = bin_start[b]; s < bin_start[b + 1]; ++s) {
        grouped_cands[run_fill[scan_cands[s].voter]++] = scan_cands[s];
      }
      for (const int v : seen) {
        const int end = run_fill[v];
        const int begin = end - run_size[v];
        BinGroup g;
        g.voter = v;
        g.chunk_begin = static_cast<int>(chunks.size());
        for (int i = begin; i < end; ++i) {
          const Candidate& c = grouped_cands[i];
          const double rho = c.d_FO.norm();
          const VoterRun one{i, i + 1, voters[v].member, c.top, c.pos, c.p, c.p, c.src_p, rho, rho,
                             0, c.d_FO, c.d_FO};
          if (i == begin) g.bounds = one;
          if ((i - begin) % kChunkLength == 0) chunks.push_back(one);
          chunks.back().end = i + 1;
          extend(chunks.back(), c, rho);
          extend(g.bounds, c, rho);
        }
        g.chunk_end = static_cast<int>(chunks.size());
        for (int h = g.chunk_begin; h < g.chunk_end; ++h) chunks[h].finish(r_max);
        groups.push_back(g);
        first_pos[v] = -1;
      }
    }
    bin_group_start[bins.size()] = static_cast<int>(groups.size());
  }

  std::vector<std::pair<int, int>> ranges;        // the neighbourhood as ranges of scan positions
  std::vector<std::pair<int, int>> bin_ranges;    // ... and as ranges of bins
  std::vector<int>& nb_groups = scratch.nb_groups;    // the neighbourhood's groups, in bin order
  std::vector<int>& run_groups = scratch.run_groups;  // the same, voter by voter in run order
  std::vector<VoterRun>& runs = scratch.runs;         // one per voter in the neighbourhood
  // the chunks of run r: run_chunks[runs[r - 1].chunk_end, runs[r].chunk_end)
  std::vector<int>& run_chunks = scratch.run_chunks;
  std::vector<int> run_begin(n_members + 1);
  std::vector<double> cap(n_members);
  std::vector<double> best(n_members);
  std::vector<int> best_voter(n_members);
  std::vector<int> best_pos(n_members);
  std::vector<int> kept_voter(n_members);
  std::vector<char> searched(n_members);
  std::vector<int> member_order(n_members);
  for (int m = 0; m < n_members; ++m) member_order[m] = m;
  std::vector<Result> out;

  for (int b = 0; b < static_cast<int>(bins.size()); ++b) {
    const VotingSpace::Bin& bin = bins[b];
    // the votes of the 3x3x3 bins around this one hold every vote within √3/2·b of its votes
    ranges.clear();
    bin_ranges.clear();
    int n = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const auto [first, last] = space.column(bin.coords + Eigen::Vector3i(dx, dy, 0));
        if (first == last) continue;
        ranges.emplace_back(bin_start[first], bin_start[last]);
        bin_ranges.emplace_back(first, last);
        n += bin_start[last] - bin_start[first];
      }
    }
    // small bins are scanned directly; the grouping below pays off only for large ones
    const bool direct = static_cast<double>(bin.end - bin.begin) * n <= kDirectScanWork;
    std::vector<int>& near = atLeast(scratch.near, n + 1);  // the direct scan's first pass

    // The neighbourhood regrouped into runs of one voter's votes: by member, by descending weight,
    // by the voter's first position in scan order, and by scan order within a run. Which vote of
    // a member is best depends only on ratings and scan positions (ties go to the vote scanned
    // first), not on the order of the search, so an origin may search run by run and skip runs
    // that cannot hold an accepted vote or cannot beat the best found. A run is its voter's
    // groups in the neighbourhood's bins, in bin order, so its votes stay in scan order.
    runs.clear();
    run_chunks.clear();
    if (!direct) {
      // only groups and chunks that come within √3/2·b of some origin of this bin (the box of
      // its votes) can hold an accepted vote; the rest are left out of the runs
      nb_groups.clear();
      seen.clear();
      for (const auto& [first, last] : bin_ranges) {
        for (int g = bin_group_start[first]; g < bin_group_start[last]; ++g) {
          if (!groups[g].bounds.mayReach(bin_lo[b], bin_hi[b], r_cull2)) continue;
          const int v = groups[g].voter;
          if (first_pos[v] < 0) {
            first_pos[v] = groups[g].bounds.first_pos;
            run_size[v] = 0;
            seen.push_back(v);
          }
          ++run_size[v];
          nb_groups.push_back(g);
        }
      }
      std::sort(seen.begin(), seen.end(), [&](int a, int b) {
        if (voters[a].member != voters[b].member) return voters[a].member < voters[b].member;
        if (voters[a].weight != voters[b].weight) return voters[a].weight > voters[b].weight;
        return first_pos[a] < first_pos[b];
      });
      int offset = 0;
      for (const int v : seen) {
        run_fill[v] = offset;
        offset += run_size[v];
      }
      run_groups.resize(nb_groups.size());
      for (const int g : nb_groups) run_groups[run_fill[groups[g].voter]++] = g;
      for (std::size_t i = 0; i < run_groups.size();) {
        const int v = groups[run_groups[i]].voter;
        const int chunk_first = static_cast<int>(run_chunks.size());
        VoterRun run;
        for (; i < run_groups.size() && groups[run_groups[i]].voter == v; ++i) {
          const BinGroup& g = groups[run_groups[i]];
          for (int h = g.chunk_begin; h < g.chunk_end; ++h) {
            if (!chunks[h].mayReach(bin_lo[b], bin_hi[b], r_cull2)) continue;
            if (static_cast<int>(run_chunks.size()) == chunk_first) {
              run = chunks[h];
            } else {
              run.merge(chunks[h]);
            }
            run_chunks.push_back(h);
          }
        }
        if (static_cast<int>(run_chunks.size()) == chunk_first) continue;
        run.chunk_end = static_cast<int>(run_chunks.size());
        runs.push_back(run);
      }
      for (VoterRun& run : runs) run.finish(r_max);
      for (const int v : seen) first_pos[v] = -1;
    }
    std::fill(run_begin.begin(), run_begin.end(), static_cast<int>(runs.size()));
    for (int r = static_cast<int>(runs.size()) - 1; r >= 0; --r) run_begin[runs[r].member] = r;
    for (int m = n_members - 1; m >= 0; --m) {
      run_begin[m] = std::min(run_begin[m], run_begin[m + 1]);
    }

    // An upper bound of what each other member can add to an origin's weight: its heaviest vote
    // in the neighbourhood (a rating never exceeds (w - 1) + 1), or 0 when it has none or only
    // negative ones (the maxima per bin are computed once). Floating-point addition and division
    // are monotone, so an origin whose bound cannot beat the bin's best confidence is skipped
    // without changing the result.
    std::fill(cap.begin(), cap.end(), 0.0);
    for (const auto& [first, last] : bin_ranges) {
      for (int k = first; k < last; ++k) {
        const double* c = &bin_cap[static_cast<std::size_t>(k) * n_members];
        for (int m = 0; m < n_members; ++m) cap[m] = std::max(cap[m], c[m]);
      }
    }

    double bin_best = -std::numeric_limits<double>::infinity();
    double bin_weight = 0;
    int bin_origin = -1;
    int previous = -1;
    for (int o = bin_start[b]; o < bin_start[b + 1]; ++o) {
      const ScanVote& origin = scan[o];
      const Eigen::Quaterniond& origin_q = scan_q[o];
      if (previous >= 0 && scan[previous].member == origin.member &&
          nearlyEqual(scan[previous].p, origin.p) && nearlyEqual(scan_q[previous], origin_q)) {
        continue;
      }
      previous = o;

      // self-vote check: where the reference votes on itself, only such votes are origins
      if (params.self_vote_check && !scan_self[o]) {
        bool sphere_has_self_vote = false;
        for (const auto& [begin, end] : ranges) {
          for (int s = begin; s < end && !sphere_has_self_vote; ++s) {
            sphere_has_self_vote = scan_self[s] && (scan[s].p - origin.p).squaredNorm() <= r2;
          }
        }
        if (sphere_has_self_vote) continue;
      }

      double bound = origin.weight;
      for (int m = 0; m < n_members; ++m) {
        if (m != origin.member) bound += cap[m];
      }
      if (bound / ism.W <= bin_best) continue;

      const Eigen::Matrix3d R_origin = origin_q.toRotationMatrix();
      std::fill(best.begin(), best.end(), -std::numeric_limits<double>::infinity());
      std::fill(best_voter.begin(), best_voter.end(), -1);
      if (direct) {
        // back-projection of every other voter's vote in the sphere (4.4 step 3, Sec. IV-C). A
        // branch-free pass over the coordinates of the neighbouring bins whose box comes near
        // enough first collects, in scan order, the votes that may lie in the sphere (the culling
        // radius covers the rounding by which this sum differs from Eigen's; the exact test
        // follows), since only a small part of a neighbourhood does.
        int n_near = 0;
        for (const auto& [first, last] : bin_ranges) {
          for (int k = first; k < last; ++k) {
            const Eigen::Array3d gap =
                (bin_lo[k] - origin.p).array().max((origin.p - bin_hi[k]).array()).max(0.0);
            if (gap.matrix().squaredNorm() > r_cull2) continue;
            for (int s = bin_start[k]; s < bin_start[k + 1]; ++s) {
              const double dx = scan_x[s] - origin.p.x();
              const double dy = scan_y[s] - origin.p.y();
              const double dz = scan_z[s] - origin.p.z();
              near[n_near] = s;
              n_near += dx * dx + dy * dy + dz * dz <= r_cull2 ? 1 : 0;
            }
          }
        }
        for (int j = 0; j < n_near; ++j) {
          const int s = near[j];
          const ScanVote& cand = scan[s];
          const int m = cand.member;
          if (m == origin.member) continue;
          // with SimpleRater the rating is the weight: a lighter or equal vote cannot replace
          if (simple && best_voter[m] >= 0 && cand.weight <= best[m]) continue;
          if ((cand.p - origin.p).squaredNorm() > r2) continue;
          const auto accepted =
              backProjectionRating(scan_cands[s], origin.p, origin_q, R_origin, r2, rater, simple);
          if (!accepted) continue;
          const double rating = *accepted;
          if (rating > best[m]) {
            best[m] = rating;
            best_voter[m] = scan_cands[s].voter;
          }
        }
      } else {
        // The search run by run, member by member. After a member falls short of its bound the
        // bound is recomputed with the values found so far (`cap` for the members not searched
        // yet), in the same summation order, and the origin is dropped once it cannot win; so
        // a losing origin usually costs the runs of one member only.
        std::fill(searched.begin(), searched.end(), 0);
        bool beaten = false;
        for (int j = 0; j < n_members && !beaten; ++j) {
          const int m = member_order[j];
          if (m == origin.member) continue;
          searched[m] = 1;
          for (int r = run_begin[m]; r < run_begin[m + 1]; ++r) {
            const VoterRun& run = runs[r];
            // runs come by descending weight, and a vote rates at most its top rating
            if (best_voter[m] >= 0) {
              if (run.top < best[m]) break;
              if (run.top == best[m] && run.first_pos > best_pos[m]) continue;
            }
            // A run can hold an accepted vote only if its box of voted positions meets the sphere
            // of radius √3/2·b around the origin and, by the triangle inequality, the source's
            // distance from the origin differs from some vote's radius by at most √3/2·b, and its
            // offsets d_FO come that close to the voter seen from the origin.
            if (!run.mayAccept(origin.p, r_cull2)) continue;
            const Eigen::Vector3d offset = R_origin.transpose() * (run.src_p - origin.p);
            if (!run.mayMatchOffset(offset, r_cull2)) continue;
            for (int h = r == 0 ? 0 : runs[r - 1].chunk_end; h < run.chunk_end; ++h) {
              const VoterRun& chunk = chunks[run_chunks[h]];
              if (best_voter[m] >= 0 && chunk.top == best[m] && chunk.first_pos > best_pos[m])
                break;
              if (!chunk.mayMatchOffset(offset, r_cull2) || !chunk.mayAccept(origin.p, r_cull2))
                continue;
              for (int i = chunk.begin; i < chunk.end; ++i) {
                const Candidate& cand = grouped_cands[i];
                if (best_voter[m] >= 0 && cand.top == best[m] && cand.pos > best_pos[m]) break;
                const auto accepted =
                    backProjectionRating(cand, origin.p, origin_q, R_origin, r2, rater, simple);
                if (!accepted) continue;
                const double rating = *accepted;
                // equal ratings go to the vote scanned first, as in a scan in neighbourhood order
                if (rating > best[m] || (rating == best[m] && cand.pos < best_pos[m])) {
                  best[m] = rating;
                  best_voter[m] = cand.voter;
                  best_pos[m] = cand.pos;
                }
              }
            }
          }
          if (best_voter[m] >= 0 && best[m] >= cap[m]) continue;
          double partial = origin.weight;
          for (int k = 0; k < n_members; ++k) {
            if (k == origin.member) continue;
            if (!searched[k]) {
              partial += cap[k];
            } else if (best_voter[k] >= 0) {
              partial += best[k];
            }
          }
          beaten = partial / ism.W <= bin_best;
          // the member that sank this origin is searched first for the next ones, which tend to
          // fail on it too
          if (beaten) {
            std::rotate(member_order.begin(), member_order.begin() + j,
                        member_order.begin() + j + 1);
          }
        }
        if (beaten) continue;
      }

      // confidence (4.5): the origin's full weight plus the best rated vote of every other key
      double weight = origin.weight;
      for (int m = 0; m < n_members; ++m) {
        if (best_voter[m] >= 0) weight += best[m];
      }
      const double confidence = weight / ism.W;
      if (confidence > bin_best) {
        bin_best = confidence;
        bin_weight = weight;
        bin_origin = o;
        kept_voter = best_voter;
        kept_voter[origin.member] = scan_cands[o].voter;
        if (confidence >= kFullConfidence) break;
      }
    }
    if (bin_origin < 0) continue;

    Result res;
    res.p = scan[bin_origin].p;
    res.q = scan_q[bin_origin];
    res.confidence = bin_best;
    res.weight = bin_weight;
    for (const int v : kept_voter) {
      if (v < 0) continue;
      const Voter& voter = voters[v];
      if (voter.input >= 0) {
        res.leaves = mergeSorted(res.leaves, {voter.input});
      } else {
        res.leaves =
            mergeSorted(res.leaves, results[ism.members[voter.member].child][voter.result].leaves);
      }
    }

    // deduplicate by equal reference pose, keeping the higher confidence
    bool merged = false;
    for (Result& existing : out) {
      if (nearlyEqual(existing.p, res.p) && nearlyEqual(existing.q, res.q)) {
        if (res.confidence > existing.confidence) existing = std::move(res);
        merged = true;
        break;
      }
    }
    if (!merged) out.push_back(std::move(res));
  }
  return out;
}

Recognizer::Recognizer(const SceneModelSet& models, const RecognitionParams& params)
    : impl_(std::make_unique<Impl>(models, params)) {}

Recognizer::~Recognizer() = default;
Recognizer::Recognizer(Recognizer&&) noexcept = default;
Recognizer& Recognizer::operator=(Recognizer&&) noexcept = default;

const RecognitionParams& Recognizer::params() const { return impl_->params; }

std::vector<SceneInstance> Recognizer::recognize(const std::vector<Observation>& input,
                                                 RecognitionStats* stats) const {
  RecognitionStats local;
  local.voters = static_cast<int>(input.size());
  std::vector<Eigen::Quaterniond> input_q;
  input_q.reserve(input.size());
  for (const Observation& obs : input)
    input_q.push_back(Eigen::Quaterniond(obs.X_WO.linear()).normalized());

  std::vector<SceneInstance> instances;
  for (int s = 0; s < static_cast<int>(impl_->trees.size()); ++s) {
    const CompiledTree& tree = impl_->trees[s];

    // level by level from the deepest ISMs up to the root (Sec. IV-B)
    std::vector<std::vector<Result>> results(tree.isms.size());
    for (int h = static_cast<int>(tree.isms_at_height.size()) - 1; h >= 0; --h) {
      for (const int i : tree.isms_at_height[h]) {
        results[i] = impl_->evaluateIsm(tree.isms[i], input, input_q, results, local.voted_poses);
        if (i != tree.root) local.voters += static_cast<int>(results[i].size());
      }
    }

    for (const Result& res : results[tree.root]) {
      SceneInstance inst;
      inst.scene = s;
      inst.X_WF = makePose(res.p, res.q);
      inst.confidence = res.confidence;
      for (const int i : res.leaves) inst.matched.push_back(input[i]);
      for (const ObjectKey& leaf : tree.leaves) {
        const bool found =
            std::any_of(inst.matched.begin(), inst.matched.end(), [&](const Observation& o) {
              return o.type == leaf.type && o.instance == leaf.instance;
            });
        if (!found) inst.missing.push_back(leaf);
      }
      instances.push_back(std::move(inst));
    }
  }
  std::stable_sort(
      instances.begin(), instances.end(),
      [](const SceneInstance& a, const SceneInstance& b) { return a.confidence > b.confidence; });
  if (stats) *stats = local;
  return instances;
}

}  // namespace asr::ism
