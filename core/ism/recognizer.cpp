#include "core/ism/recognizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/ism/voting_space.h"

namespace asr::ism {
namespace {

// Poses are equal when every position coordinate and quaternion component differs by less than
// this (the original's GeometryHelper tolerance, no sign canonicalisation).
constexpr double kPoseEqualTol = 1e-5;
// A bin stops searching once a result reaches this confidence (ism-original.md 4.4, step 5).
constexpr double kFullConfidence = 1.0 - 1e-6;
// A self-vote has a radius below this (metres) and an identity relative orientation.
constexpr double kSelfVoteRadius = 1e-5;
// Slack (metres) of the culling tests on groups of votes (VoterRun); far above the rounding
// errors by which they differ from the exact per-vote tests, so they never reject a vote that
// would be accepted.
constexpr double kCullMargin = 1e-6;
// The most votes in one chunk of a voter's run: consecutive votes of a voter come from
// neighbouring time steps and one bin, so short chunks have tight bounds.
constexpr int kChunkLength = 8;
// A bin whose origins times neighbourhood votes stay below this is searched by a direct scan of
// its neighbourhood; above it, regrouping the votes into runs (VoterRun) pays off. Both give the
// same result.
constexpr double kDirectScanWork = 100000;

bool nearlyEqual(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return ((a - b).array().abs() < kPoseEqualTol).all();
}

bool nearlyEqual(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return ((a.coeffs() - b.coeffs()).array().abs() < kPoseEqualTol).all();
}

// The highest rating a vote of source weight w can get: w with SimpleRater, (w - 1) + 1 with
// APORater (its scores are at most 1; computed as the rater adds, so it holds after rounding).
double topRating(double w, bool simple) { return simple ? w : w - 1.0 + 1.0; }

bool isSelfVote(const Vote& v) {
  return v.radius < kSelfVoteRadius &&
         nearlyEqual(v.objectToRefPoseQuat.normalized(), Eigen::Quaterniond::Identity());
}

// A vote with its polar encoding expanded into offsets, precomputed once per model.
struct CompiledVote {
  Eigen::Vector3d d_OF;     // position of F in the frame of o: R(objectToRefQuat) x̂ radius
  Eigen::Quaterniond q_OF;  // objectToRefPoseQuat
  Eigen::Vector3d d_FO;     // position of o in the frame of F: R(refToObjectQuat) x̂ radius
  Eigen::Quaterniond q_FO;  // refToObjectPoseQuat
  bool self_vote = false;   // a vote of the reference object on its own pose
};

struct CompiledMember {
  ObjectKey key;   // object member; {-1, -1} for a child ISM
  int child = -1;  // child ISM index in the tree
  int vote_begin = 0;
  int vote_count = 0;
  int rank = 0;  // position in the order in which a bin tries origins
};

struct CompiledIsm {
  std::vector<CompiledMember> members;
  std::vector<CompiledVote> votes;
  double W = 0;
  int parent = -1;
  int parent_member = -1;  // index of this ISM's member in the parent
  int height = 0;
};

struct CompiledTree {
  std::vector<CompiledIsm> isms;
  int root = 0;
  std::vector<std::vector<int>> isms_at_height;
  std::vector<ObjectKey> leaves;  // distinct object members of all ISMs
};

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

// One voted reference pose with what the back-projection test of its vote needs.
struct VotedPose {
  Eigen::Vector3d p;        // voted reference position
  Eigen::Quaterniond q;     // voted reference orientation
  Eigen::Vector3d d_FO;     // the vote's offset from reference to source object
  Eigen::Quaterniond q_FO;  // the vote's orientation of the source relative to the reference
  Eigen::Vector3d src_p;    // the source object's actual pose
  Eigen::Quaterniond src_q;
  double weight = 1.0;  // the source's weight
  int member = -1;
  int voter = -1;
  int rank = 0;
  bool self_vote = false;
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

// Consecutive candidates of one voter in a neighbourhood (cands[begin, end)) with bounds that
// let an origin reject them all at once: a voter's whole run, or a chunk of it.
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
  int chunk_end = 0;  // a voter's run: its chunks are chunks[previous run's chunk_end, chunk_end)
  Eigen::Vector3d d_lo;  // bounding box of their offsets d_FO
  Eigen::Vector3d d_hi;

  // Whether some candidate may pass the sphere test and the back-projection distance test of an
  // origin at p (r: the tolerance √3/2·b): its box of voted positions must come within r of p,
  // and by the triangle inequality the source's distance from p must differ from some vote
  // radius by at most r.
  bool mayAccept(const Eigen::Vector3d& p, double r) const {
    const Eigen::Array3d gap = (lo - p).array().max((p - hi).array()).max(0.0);
    if (gap.matrix().norm() > r + kCullMargin) return false;
    const double dist = (src_p - p).norm();
    return dist <= rho_max + r + kCullMargin && dist >= rho_min - r - kCullMargin;
  }

  // Whether some candidate's offset d_FO may lie within r of `offset`, the voter's position in
  // the frame of the origin (R_origin^T (src_p - p)): the back-projection distance
  // |p + R_origin d_FO - src_p| equals |d_FO - offset| up to rounding, which the margin covers.
  bool mayMatchOffset(const Eigen::Vector3d& offset, double r) const {
    const Eigen::Array3d gap = (d_lo - offset).array().max((offset - d_hi).array()).max(0.0);
    return gap.matrix().norm() <= r + kCullMargin;
  }
};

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

CompiledIsm compileIsm(const SceneModelSet& models, const IsmTree& tree, int index) {
  const Ism& ism = tree.isms[index];
  const auto where = "Recognizer: ISM '" + ism.name + "' of scene '" + tree.scene_name + "'";
  if (!(ism.expected_max_weight > 0)) {
    throw std::invalid_argument(where + " has expected_max_weight " +
                                std::to_string(ism.expected_max_weight) + ", must be > 0");
  }
  CompiledIsm out;
  out.W = ism.expected_max_weight;
  out.parent = ism.parent;
  out.height = ism.height;

  // Bins try origins grouped by voter (type name, instance string) in lexicographic order, as the
  // original's std::map keyed by these strings does; a child ISM votes as (its name, "").
  std::vector<std::pair<std::string, std::string>> names;
  for (const IsmMember& m : ism.members) {
    CompiledMember c;
    c.key = m.object;
    c.child = m.child_ism;
    c.vote_begin = m.vote_begin;
    c.vote_count = m.vote_count;
    if (m.vote_begin < 0 || m.vote_count < 0 ||
        m.vote_begin + m.vote_count > static_cast<int>(ism.votes.size())) {
      throw std::invalid_argument(where + " has a member whose votes lie outside Ism::votes");
    }
    if (m.isChildIsm()) {
      if (m.child_ism >= static_cast<int>(tree.isms.size())) {
        throw std::invalid_argument(where + " has a child index out of range");
      }
      names.emplace_back(tree.isms[m.child_ism].name, "");
    } else {
      if (m.object.type < 0 || m.object.type >= static_cast<int>(models.type_names.size()) ||
          m.object.instance < 0 ||
          m.object.instance >= static_cast<int>(models.instance_ids.size())) {
        throw std::invalid_argument(where + " has a member with an unknown type or instance id");
      }
      names.emplace_back(models.type_names[m.object.type], models.instance_ids[m.object.instance]);
    }
    out.members.push_back(c);
  }
  std::vector<int> order(out.members.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return names[a] < names[b]; });
  for (int r = 0; r < static_cast<int>(order.size()); ++r) out.members[order[r]].rank = r;

  out.votes.reserve(ism.votes.size());
  for (const Vote& v : ism.votes) {
    CompiledVote c;
    c.d_OF = v.objectToRefQuat.normalized() * Eigen::Vector3d::UnitX() * v.radius;
    c.q_OF = v.objectToRefPoseQuat.normalized();
    c.d_FO = v.refToObjectQuat.normalized() * Eigen::Vector3d::UnitX() * v.radius;
    c.q_FO = v.refToObjectPoseQuat.normalized();
    c.self_vote = false;
    out.votes.push_back(c);
  }
  if (ism.reference_member >= 0 && ism.reference_member < static_cast<int>(ism.members.size())) {
    const IsmMember& ref = ism.members[ism.reference_member];
    for (int k = ref.vote_begin; k < ref.vote_begin + ref.vote_count; ++k) {
      out.votes[k].self_vote = isSelfVote(ism.votes[k]);
    }
  }
  return out;
}

CompiledTree compileTree(const SceneModelSet& models, const IsmTree& tree) {
  const int n = static_cast<int>(tree.isms.size());
  if (tree.root < 0 || tree.root >= n) {
    throw std::invalid_argument("Recognizer: scene '" + tree.scene_name + "' has no root ISM");
  }
  CompiledTree out;
  out.root = tree.root;
  int max_height = 0;
  for (int i = 0; i < n; ++i) {
    out.isms.push_back(compileIsm(models, tree, i));
    max_height = std::max(max_height, tree.isms[i].height);
  }
  out.isms_at_height.resize(max_height + 1);
  for (int i = 0; i < n; ++i) {
    const Ism& ism = tree.isms[i];
    if (ism.height < 0) {
      throw std::invalid_argument("Recognizer: ISM '" + ism.name + "' has a negative height");
    }
    out.isms_at_height[ism.height].push_back(i);
    for (int m = 0; m < static_cast<int>(ism.members.size()); ++m) {
      const IsmMember& member = ism.members[m];
      if (member.isChildIsm()) {
        CompiledIsm& child = out.isms[member.child_ism];
        if (child.parent_member >= 0 || tree.isms[member.child_ism].parent != i ||
            tree.isms[member.child_ism].height != ism.height + 1) {
          throw std::invalid_argument("Recognizer: ISM '" + tree.isms[member.child_ism].name +
                                      "' is not a proper child of '" + ism.name + "'");
        }
        child.parent_member = m;
      } else if (std::find(out.leaves.begin(), out.leaves.end(), member.object) ==
                 out.leaves.end()) {
        out.leaves.push_back(member.object);
      }
    }
  }
  return out;
}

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

  // every voter casts every vote of its member (Sec. IV-A: T_F = T * T_oF)
  std::vector<VotedPose> voted;
  int n_votes = 0;
  for (const Voter& voter : voters) n_votes += ism.members[voter.member].vote_count;
  voted.reserve(n_votes);
  for (int v = 0; v < static_cast<int>(voters.size()); ++v) {
    const Voter& voter = voters[v];
    const CompiledMember& member = ism.members[voter.member];
    for (int k = member.vote_begin; k < member.vote_begin + member.vote_count; ++k) {
      const CompiledVote& vote = ism.votes[k];
      VotedPose vp;
      vp.p = voter.p + voter.R * vote.d_OF;
      vp.q = voter.q * vote.q_OF;
      vp.d_FO = vote.d_FO;
      vp.q_FO = vote.q_FO;
      vp.src_p = voter.p;
      vp.src_q = voter.q;
      vp.weight = voter.weight;
      vp.member = voter.member;
      vp.voter = v;
      vp.rank = member.rank;
      vp.self_vote = vote.self_vote;
      voted.push_back(vp);
    }
  }

  voted_poses += static_cast<int>(voted.size());
  const bool simple = rater.type() == RaterType::Simple;

  // the order in which a bin tries origins: by voter key, within a key by descending weight.
  // Equal weights keep the order that the original's unstable std::sort by weight leaves
  // (libstdc++), which decides which of equally good origins becomes a sub-ISM's reference pose
  // and so the votes of its parent; the golden parity test depends on it.
  // Sorting indices instead of the large VotedPose records performs the same comparisons at the
  // same positions, so it yields the same permutation.
  std::vector<int> order(voted.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return voted[a].weight > voted[b].weight; });
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return voted[a].rank < voted[b].rank; });
  VotingSpace space(params.sensitivity);
  for (int i = 0; i < static_cast<int>(order.size()); ++i) space.insert(voted[order[i]].p, i);
  space.sortBins();

  // The votes in scan order: bins ascending by (x, y, z), within a bin in the origin order above.
  // A 3x3x3 neighbourhood read bin by bin (dx, dy, dz ascending) visits its votes in this order,
  // so a bin's votes are one range of these arrays and a neighbourhood is nine ranges (the three
  // bins along z are adjacent in the order). Positions in it decide ties like the original's scan.
  const std::vector<VotingSpace::Bin>& bins = space.bins();
  const int n_voted = static_cast<int>(voted.size());
  std::vector<ScanVote> scan;                // hot part: read for every neighbourhood vote
  std::vector<Candidate> scan_cands;         // what the back-projection test reads
  std::vector<Eigen::Quaterniond> scan_q;    // voted reference orientation (origins)
  std::vector<char> scan_self;               // self-vote flag
  std::vector<int> bin_start(bins.size() + 1);
  scan.reserve(n_voted);
  scan_cands.reserve(n_voted);
  scan_q.reserve(n_voted);
  scan_self.reserve(n_voted);
  for (int b = 0; b < static_cast<int>(bins.size()); ++b) {
    bin_start[b] = static_cast<int>(scan.size());
    for (const int item : bins[b].items) {
      const VotedPose& v = voted[order[item]];
      const int s = static_cast<int>(scan.size());
      scan.push_back(ScanVote{v.p, v.weight, v.member});
      scan_cands.push_back(Candidate{v.p, v.d_FO, v.src_p, v.q_FO, v.src_q, v.weight,
                                     topRating(v.weight, simple), v.voter, s});
      scan_q.push_back(v.q);
      scan_self.push_back(v.self_vote ? 1 : 0);
    }
  }
  bin_start[bins.size()] = n_voted;

  const int n_members = static_cast<int>(ism.members.size());
  const double r2 = rater.maxDistanceSquared();
  const double r_max = std::sqrt(r2);
  std::vector<int> neighbourhood;                 // scan positions, for the grouped search
  std::vector<std::pair<int, int>> ranges;        // the neighbourhood as ranges of scan positions
  std::vector<int> first_pos(voters.size(), -1);  // per voter, -1 outside the current bin
  std::vector<int> run_size(voters.size());
  std::vector<int> run_fill(voters.size());
  std::vector<int> seen;  // the voters in the neighbourhood
  std::vector<int> grouped;
  std::vector<Candidate> cands;
  std::vector<VoterRun> runs;    // one per voter in the neighbourhood
  std::vector<VoterRun> chunks;  // the runs cut into pieces of at most kChunkLength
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
    int n = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        int first = -1;
        int last = -1;
        for (int dz = -1; dz <= 1; ++dz) {
          const int k = space.findIndex(bin.coords + Eigen::Vector3i(dx, dy, dz));
          if (k < 0) continue;
          if (first < 0) first = k;
          last = k;
        }
        if (first < 0) continue;
        ranges.emplace_back(bin_start[first], bin_start[last + 1]);
        n += bin_start[last + 1] - bin_start[first];
      }
    }
    // small bins are scanned directly; the grouping below pays off only for large ones
    const bool direct = static_cast<double>(bin.items.size()) * n <= kDirectScanWork;
    neighbourhood.clear();
    if (!direct) {
      for (const auto& [begin, end] : ranges) {
        for (int s = begin; s < end; ++s) neighbourhood.push_back(s);
      }
    }

    // The neighbourhood regrouped into runs of one voter's votes: by member, by descending weight,
    // by the voter's first position in scan order, and by scan order within a run. Which vote of
    // a member is best depends only on ratings and scan positions (ties go to the vote scanned
    // first), not on the order of the search, so an origin may search run by run and skip runs
    // that cannot hold an accepted vote or cannot beat the best found.
    seen.clear();
    for (int pos = 0; pos < (direct ? 0 : n); ++pos) {
      const int v = scan_cands[neighbourhood[pos]].voter;
      if (first_pos[v] < 0) {
        first_pos[v] = pos;
        run_size[v] = 0;
        seen.push_back(v);
      }
      ++run_size[v];
    }
    std::sort(seen.begin(), seen.end(), [&](int a, int b) {
      if (voters[a].member != voters[b].member) return voters[a].member < voters[b].member;
      if (voters[a].weight != voters[b].weight) return voters[a].weight > voters[b].weight;
      return first_pos[a] < first_pos[b];
    });
    {
      int offset = 0;
      for (const int v : seen) {
        run_fill[v] = offset;
        offset += run_size[v];
      }
    }
    grouped.resize(direct ? 0 : n);
    for (int pos = 0; pos < static_cast<int>(grouped.size()); ++pos) {
      grouped[run_fill[scan_cands[neighbourhood[pos]].voter]++] = pos;
    }
    cands.clear();
    runs.clear();
    chunks.clear();
    for (const int pos : grouped) {
      const Candidate& v = scan_cands[neighbourhood[pos]];
      const int member = scan[neighbourhood[pos]].member;
      const double top = v.top;
      const double rho = v.d_FO.norm();
      const bool new_run = runs.empty() || cands.back().voter != v.voter;
      if (new_run) {
        runs.push_back(VoterRun{static_cast<int>(cands.size()), 0, member, top, pos, v.p, v.p,
                                v.src_p, rho, rho, 0, v.d_FO, v.d_FO});
      }
      if (new_run || chunks.back().end - chunks.back().begin == kChunkLength) {
        chunks.push_back(VoterRun{static_cast<int>(cands.size()), 0, member, top, pos, v.p, v.p,
                                  v.src_p, rho, rho, 0, v.d_FO, v.d_FO});
      }
      runs.back().chunk_end = static_cast<int>(chunks.size());
      for (VoterRun* run : {&runs.back(), &chunks.back()}) {
        run->end = static_cast<int>(cands.size()) + 1;
        run->lo = run->lo.cwiseMin(v.p);
        run->hi = run->hi.cwiseMax(v.p);
        run->rho_min = std::min(run->rho_min, rho);
        run->rho_max = std::max(run->rho_max, rho);
        run->d_lo = run->d_lo.cwiseMin(v.d_FO);
        run->d_hi = run->d_hi.cwiseMax(v.d_FO);
      }
      cands.push_back(v);
      cands.back().pos = pos;
    }
    for (const int v : seen) first_pos[v] = -1;
    std::fill(run_begin.begin(), run_begin.end(), static_cast<int>(runs.size()));
    for (int r = static_cast<int>(runs.size()) - 1; r >= 0; --r) run_begin[runs[r].member] = r;
    for (int m = n_members - 1; m >= 0; --m) {
      run_begin[m] = std::min(run_begin[m], run_begin[m + 1]);
    }

    // An upper bound of what each other member can add to an origin's weight: its heaviest vote
    // in the neighbourhood (a rating never exceeds (w - 1) + 1), or 0 when it has none or only
    // negative ones. Floating-point addition and division are monotone, so an origin whose bound
    // cannot beat the bin's best confidence is skipped without changing the result.
    std::fill(cap.begin(), cap.end(), 0.0);
    for (const auto& [begin, end] : ranges) {
      for (int s = begin; s < end; ++s) {
        cap[scan[s].member] = std::max(cap[scan[s].member], scan_cands[s].top);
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
        // back-projection of every other voter's vote in the sphere (4.4 step 3, Sec. IV-C)
        for (const auto& [begin, end] : ranges) {
          for (int s = begin; s < end; ++s) {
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
            if (!run.mayAccept(origin.p, r_max)) continue;
            const Eigen::Vector3d offset = R_origin.transpose() * (run.src_p - origin.p);
            if (!run.mayMatchOffset(offset, r_max)) continue;
            for (int h = r == 0 ? 0 : runs[r - 1].chunk_end; h < run.chunk_end; ++h) {
              const VoterRun& chunk = chunks[h];
              if (best_voter[m] >= 0 && chunk.top == best[m] && chunk.first_pos > best_pos[m])
                break;
              if (!chunk.mayMatchOffset(offset, r_max) || !chunk.mayAccept(origin.p, r_max))
                continue;
              for (int i = chunk.begin; i < chunk.end; ++i) {
                const Candidate& cand = cands[i];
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
