#include "core/ism/bin_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asr::ism::detail {
namespace {

// A bin stops searching once a result reaches this confidence (docs/original-system.md, ISM bin
// search, step 5).
constexpr double kFullConfidence = 1.0 - 1e-6;

}  // namespace

BinSearch::BinSearch(const CompiledIsm& ism, const std::vector<Voter>& voters,
                     const CastVotes& votes, const Rater& rater, bool self_vote_check)
    : ism_(ism),
      voters_(voters),
      votes_(votes),
      rater_(rater),
      self_vote_check_(self_vote_check),
      simple_(rater.type() == RaterType::Simple),
      n_members_(static_cast<int>(ism.members.size())),
      r2_(rater.maxDistanceSquared()),
      r_max_(std::sqrt(r2_)),
      r_cull2_((r_max_ + kCullMargin) * (r_max_ + kCullMargin)),
      run_begin_(n_members_ + 1),
      first_pos_(voters.size(), -1),
      run_size_(voters.size()),
      run_fill_(voters.size()),
      cap_(n_members_),
      best_(n_members_),
      best_voter_(n_members_),
      best_pos_(n_members_),
      searched_(n_members_),
      member_order_(n_members_) {
  for (int m = 0; m < n_members_; ++m) member_order_[m] = m;
}

void BinSearch::gatherNeighbourhood(int b) {
  // the votes of the 3x3x3 bins around this one hold every vote within √3/2·b of its votes
  const VotingSpace::Bin& bin = votes_.space.bins()[b];
  ranges_.clear();
  bin_ranges_.clear();
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const auto [first, last] = votes_.space.column(bin.coords + Eigen::Vector3i(dx, dy, 0));
      if (first == last) continue;
      ranges_.emplace_back(votes_.bin_start[first], votes_.bin_start[last]);
      bin_ranges_.emplace_back(first, last);
    }
  }
}

// The neighbourhood regrouped into runs of one voter's votes: by member, by descending weight,
// by the voter's first position in scan order, and by scan order within a run. Which vote of a
// member is best depends only on ratings and scan positions (ties go to the vote scanned first),
// not on the order of the search, so an origin may search run by run and skip runs that cannot
// hold an accepted vote or cannot beat the best found. A run is its voter's groups in the
// neighbourhood's bins, in bin order, so its votes stay in scan order.
void BinSearch::buildRuns(int b) {
  const auto& groups = votes_.groups;
  const auto& chunks = votes_.chunks;
  const Eigen::Vector3d& box_lo = votes_.bin_lo[b];
  const Eigen::Vector3d& box_hi = votes_.bin_hi[b];
  // only groups and chunks that come within √3/2·b of some origin of this bin (the box of its
  // votes) can hold an accepted vote; the rest are left out of the runs
  nb_groups_.clear();
  seen_.clear();
  for (const auto& [first, last] : bin_ranges_) {
    for (int g = votes_.bin_group_start[first]; g < votes_.bin_group_start[last]; ++g) {
      if (!groups[g].bounds.mayReach(box_lo, box_hi, r_cull2_)) continue;
      const int v = groups[g].voter;
      if (first_pos_[v] < 0) {
        first_pos_[v] = groups[g].bounds.first_pos;
        run_size_[v] = 0;
        seen_.push_back(v);
      }
      ++run_size_[v];
      nb_groups_.push_back(g);
    }
  }
  std::sort(seen_.begin(), seen_.end(), [&](int a, int b) {
    if (voters_[a].member != voters_[b].member) return voters_[a].member < voters_[b].member;
    if (voters_[a].weight != voters_[b].weight) return voters_[a].weight > voters_[b].weight;
    return first_pos_[a] < first_pos_[b];
  });
  int offset = 0;
  for (const int v : seen_) {
    run_fill_[v] = offset;
    offset += run_size_[v];
  }
  run_groups_.resize(nb_groups_.size());
  for (const int g : nb_groups_) run_groups_[run_fill_[groups[g].voter]++] = g;
  for (std::size_t i = 0; i < run_groups_.size();) {
    const int v = groups[run_groups_[i]].voter;
    const int chunk_first = static_cast<int>(run_chunks_.size());
    VoterRun run;
    for (; i < run_groups_.size() && groups[run_groups_[i]].voter == v; ++i) {
      const BinGroup& g = groups[run_groups_[i]];
      for (int h = g.chunk_begin; h < g.chunk_end; ++h) {
        if (!chunks[h].mayReach(box_lo, box_hi, r_cull2_)) continue;
        if (static_cast<int>(run_chunks_.size()) == chunk_first) {
          run = chunks[h];
        } else {
          run.merge(chunks[h]);
        }
        run_chunks_.push_back(h);
      }
    }
    if (static_cast<int>(run_chunks_.size()) == chunk_first) continue;
    run.chunk_end = static_cast<int>(run_chunks_.size());
    runs_.push_back(run);
  }
  for (VoterRun& run : runs_) run.finish(r_max_);
  for (const int v : seen_) first_pos_[v] = -1;
}

// An upper bound of what each other member can add to an origin's weight: its heaviest vote in
// the neighbourhood (a rating never exceeds (w - 1) + 1), or 0 when it has none or only negative
// ones (the maxima per bin are computed once). Floating-point addition and division are
// monotone, so an origin whose bound cannot beat the bin's best confidence is skipped without
// changing the result.
void BinSearch::computeCaps() {
  std::fill(cap_.begin(), cap_.end(), 0.0);
  for (const auto& [first, last] : bin_ranges_) {
    for (int k = first; k < last; ++k) {
      const double* c = &votes_.bin_cap[static_cast<std::size_t>(k) * n_members_];
      for (int m = 0; m < n_members_; ++m) cap_[m] = std::max(cap_[m], c[m]);
    }
  }
}

// self-vote check: where the reference votes on itself, only such votes are origins
bool BinSearch::selfVoteRejects(int o) const {
  if (votes_.scan_self[o]) return false;
  const Eigen::Vector3d& origin_p = votes_.scan[o].p;
  for (const auto& [begin, end] : ranges_) {
    for (int s = begin; s < end; ++s) {
      if (votes_.scan_self[s] && (votes_.scan[s].p - origin_p).squaredNorm() <= r2_) return true;
    }
  }
  return false;
}

// The search run by run, member by member. After a member falls short of its bound the bound is
// recomputed with the values found so far (cap_ for the members not searched yet), in the same
// summation order, and the origin is dropped once it cannot win; so a losing origin usually costs
// the runs of one member only.
bool BinSearch::searchRuns(int o, const Eigen::Quaterniond& origin_q,
                           const Eigen::Matrix3d& R_origin, double bin_best) {
  const ScanVote& origin = votes_.scan[o];
  std::fill(searched_.begin(), searched_.end(), 0);
  for (int j = 0; j < n_members_; ++j) {
    const int m = member_order_[j];
    if (m == origin.member) continue;
    searched_[m] = 1;
    for (int r = run_begin_[m]; r < run_begin_[m + 1]; ++r) {
      const VoterRun& run = runs_[r];
      // runs come by descending weight, and a vote rates at most its top rating
      if (best_voter_[m] >= 0) {
        if (run.top < best_[m]) break;
        if (run.top == best_[m] && run.first_pos > best_pos_[m]) continue;
      }
      // A run can hold an accepted vote only if its box of voted positions meets the sphere of
      // radius √3/2·b around the origin and, by the triangle inequality, the source's distance
      // from the origin differs from some vote's radius by at most √3/2·b, and its offsets d_FO
      // come that close to the voter seen from the origin.
      if (!run.mayAccept(origin.p, r_cull2_)) continue;
      const Eigen::Vector3d offset = R_origin.transpose() * (run.src_p - origin.p);
      if (!run.mayMatchOffset(offset, r_cull2_)) continue;
      for (int h = r == 0 ? 0 : runs_[r - 1].chunk_end; h < run.chunk_end; ++h) {
        const VoterRun& chunk = votes_.chunks[run_chunks_[h]];
        if (best_voter_[m] >= 0 && chunk.top == best_[m] && chunk.first_pos > best_pos_[m]) break;
        if (!chunk.mayMatchOffset(offset, r_cull2_) || !chunk.mayAccept(origin.p, r_cull2_))
          continue;
        for (int i = chunk.begin; i < chunk.end; ++i) {
          const Candidate& cand = votes_.grouped_cands[i];
          if (best_voter_[m] >= 0 && cand.top == best_[m] && cand.pos > best_pos_[m]) break;
          const Voter& voter = voters_[cand.voter];
          const CompiledVote& vote = ism_.votes[cand.vote];
          const auto accepted =
              backProjectionRating(cand, vote.d_FO, vote.q_FO, voter.p, voter.q, origin.p, origin_q,
                                   R_origin, r2_, rater_, simple_);
          if (!accepted) continue;
          const double rating = *accepted;
          // equal ratings go to the vote scanned first, as in a scan in neighbourhood order
          if (rating > best_[m] || (rating == best_[m] && cand.pos < best_pos_[m])) {
            best_[m] = rating;
            best_voter_[m] = cand.voter;
            best_pos_[m] = cand.pos;
          }
        }
      }
    }
    if (best_voter_[m] >= 0 && best_[m] >= cap_[m]) continue;
    double partial = origin.weight;
    for (int k = 0; k < n_members_; ++k) {
      if (k == origin.member) continue;
      if (!searched_[k]) {
        partial += cap_[k];
      } else if (best_voter_[k] >= 0) {
        partial += best_[k];
      }
    }
    if (partial / ism_.W <= bin_best) {
      // the member that sank this origin is searched first for the next ones, which tend to
      // fail on it too
      std::rotate(member_order_.begin(), member_order_.begin() + j, member_order_.begin() + j + 1);
      return false;
    }
  }
  return true;
}

bool BinSearch::search(int b, BinBest& out) {
  const int begin = votes_.bin_start[b], end = votes_.bin_start[b + 1];
  gatherNeighbourhood(b);
  runs_.clear();
  run_chunks_.clear();
  buildRuns(b);
  std::fill(run_begin_.begin(), run_begin_.end(), static_cast<int>(runs_.size()));
  for (int r = static_cast<int>(runs_.size()) - 1; r >= 0; --r) run_begin_[runs_[r].member] = r;
  for (int m = n_members_ - 1; m >= 0; --m) {
    run_begin_[m] = std::min(run_begin_[m], run_begin_[m + 1]);
  }
  computeCaps();

  double bin_best = -std::numeric_limits<double>::infinity();
  out.origin = -1;
  int previous = -1;
  int bound_member = -1;  // the upper bound of the last origin's member and weight
  double bound_weight = 0, bound = 0;
  // origin orientations are computed only when needed; the last one is kept
  int oriented = -1;
  Eigen::Quaterniond oriented_q;
  const auto orientationOf = [&](int s) -> const Eigen::Quaterniond& {
    if (s != oriented) {
      oriented_q = votedOrientation(ism_, voters_, votes_, s);
      oriented = s;
    }
    return oriented_q;
  };
  for (int o = begin; o < end; ++o) {
    const ScanVote& origin = votes_.scan[o];
    // a vote equal to the previous origin in pose is the same origin
    if (previous >= 0 && votes_.scan[previous].member == origin.member &&
        nearlyEqual(votes_.scan[previous].p, origin.p)) {
      const Eigen::Quaterniond previous_q = orientationOf(previous);
      if (nearlyEqual(previous_q, orientationOf(o))) continue;
    }
    previous = o;
    if (self_vote_check_ && selfVoteRejects(o)) continue;

    // consecutive origins mostly share member and weight, and so the bound
    if (origin.member != bound_member || origin.weight != bound_weight) {
      bound_member = origin.member;
      bound_weight = origin.weight;
      bound = origin.weight;
      for (int m = 0; m < n_members_; ++m) {
        if (m != origin.member) bound += cap_[m];
      }
    }
    if (bound / ism_.W <= bin_best) continue;

    const Eigen::Quaterniond origin_q = orientationOf(o);
    const Eigen::Matrix3d R_origin = origin_q.toRotationMatrix();
    std::fill(best_.begin(), best_.end(), -std::numeric_limits<double>::infinity());
    std::fill(best_voter_.begin(), best_voter_.end(), -1);
    if (!searchRuns(o, origin_q, R_origin, bin_best)) continue;

    // confidence (ISM confidence): the origin's full weight plus the best rated vote of every other
    // key
    double weight = origin.weight;
    for (int m = 0; m < n_members_; ++m) {
      if (best_voter_[m] >= 0) weight += best_[m];
    }
    const double confidence = weight / ism_.W;
    if (confidence > bin_best) {
      bin_best = confidence;
      out.origin = o;
      out.confidence = confidence;
      out.weight = weight;
      out.voters = best_voter_;
      out.voters[origin.member] = votes_.scan_voter[o];
      if (confidence >= kFullConfidence) break;
    }
  }
  return out.origin >= 0;
}

}  // namespace asr::ism::detail
