#include "core/ism/cast_votes.h"

#include <algorithm>

namespace asr::ism::detail {
namespace {

// The most votes in one chunk of a voter's group: consecutive votes of a voter come from
// neighbouring time steps and one bin, so short chunks have tight bounds.
constexpr int kChunkLength = 8;

template <class T>
std::vector<T>& atLeast(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
  return v;
}

// The origin order (cast_voter, cast_vote, order) and the voted positions in it (ordered_p).
void orderOrigins(const CompiledIsm& ism, const std::vector<Voter>& voters, CastVotes& scratch) {
  // every voter casts every vote of its member, voter by voter (the positions follow below, in
  // origin order: the order depends on weights and ranks only)
  const int n_voted = scratch.n_voted;
  std::vector<int>& cast_voter = atLeast(scratch.cast_voter, n_voted);
  std::vector<int>& cast_vote = atLeast(scratch.cast_vote, n_voted);  // index into ism.votes
  {
    int i = 0;
    for (int v = 0; v < static_cast<int>(voters.size()); ++v) {
      const CompiledMember& member = ism.members[voters[v].member];
      for (int k = member.vote_begin; k < member.vote_begin + member.vote_count; ++k, ++i) {
        cast_voter[i] = v;
        cast_vote[i] = k;
      }
    }
  }
  // the order in which a bin tries origins: by voter key, within a key by descending weight.
  // Equal weights keep the order that the original's unstable std::sort by weight leaves
  // (libstdc++), which decides which of equally good origins becomes a sub-ISM's reference pose
  // and so the votes of its parent; the golden parity test depends on it.
  // std::sort's permutation depends only on the outcomes of its comparisons, so sorting the cast
  // indices by their votes' weights yields the one the original's sort of vote records does; when
  // all voters weigh the same (the leaves of a tree) every comparison is false and needs no
  // look-up. The stable sort by rank that follows is a counting sort.
  std::vector<int>& by_weight = atLeast(scratch.by_weight, n_voted);
  std::vector<double>& cast_weight = atLeast(scratch.cast_weight, n_voted);
  bool equal_weights = true;
  for (const Voter& voter : voters)
    equal_weights = equal_weights && voter.weight == voters[0].weight;
  for (int i = 0; i < n_voted; ++i) {
    by_weight[i] = i;
    cast_weight[i] = voters[cast_voter[i]].weight;
  }
  if (equal_weights) {
    std::sort(by_weight.begin(), by_weight.begin() + n_voted, [](int, int) { return false; });
  } else {
    std::sort(by_weight.begin(), by_weight.begin() + n_voted,
              [&](int a, int b) { return cast_weight[a] > cast_weight[b]; });
  }
  std::vector<int>& order = atLeast(scratch.order, n_voted);
  {
    std::vector<int> voter_rank(voters.size());
    for (std::size_t v = 0; v < voters.size(); ++v)
      voter_rank[v] = ism.members[voters[v].member].rank;
    std::vector<int> rank_start(ism.members.size() + 1, 0);
    for (int k = 0; k < n_voted; ++k) ++rank_start[voter_rank[cast_voter[by_weight[k]]] + 1];
    for (std::size_t r = 1; r < rank_start.size(); ++r) rank_start[r] += rank_start[r - 1];
    for (int k = 0; k < n_voted; ++k) {
      const int cast = by_weight[k];
      order[rank_start[voter_rank[cast_voter[cast]]]++] = cast;
    }
  }
  // the voted reference positions (Sec. IV-A: T_F = T * T_oF), in origin order
  std::vector<Eigen::Vector3d>& ordered_p = scratch.ordered_p;
  ordered_p.resize(n_voted);
  for (int i = 0; i < n_voted; ++i) {
    const Voter& voter = voters[cast_voter[order[i]]];
    ordered_p[i] = voter.p + voter.R * ism.votes[cast_vote[order[i]]].d_OF;
  }
}

// The grid over the voted positions and the arrays in scan order, with per bin its range, box
// and rating caps.
void layOutScanOrder(const CompiledIsm& ism, const std::vector<Voter>& voters, double sensitivity,
                     bool simple, CastVotes& scratch) {
  const int n_voted = scratch.n_voted;
  const std::vector<int>& order = scratch.order;
  const std::vector<int>& cast_voter = scratch.cast_voter;
  const std::vector<int>& cast_vote = scratch.cast_vote;
  const std::vector<Eigen::Vector3d>& ordered_p = scratch.ordered_p;
  VotingSpace& space = scratch.space;
  if (space.binSize() != sensitivity) space = VotingSpace(sensitivity);
  space.assign(ordered_p);

  // The votes in scan order (CastVotes).
  const std::vector<VotingSpace::Bin>& bins = space.bins();
  const int n_members = static_cast<int>(ism.members.size());
  std::vector<ScanVote>& scan = atLeast(scratch.scan, n_voted);
  std::vector<int>& scan_cast = atLeast(scratch.scan_cast, n_voted);
  std::vector<int>& scan_voter = atLeast(scratch.scan_voter, n_voted);
  std::vector<char>& scan_self = atLeast(scratch.scan_self, n_voted);
  std::vector<int>& bin_start = scratch.bin_start;
  bin_start.resize(bins.size() + 1);
  std::vector<double>& bin_cap = scratch.bin_cap;
  bin_cap.assign(bins.size() * n_members, 0.0);
  std::vector<Eigen::Vector3d>& bin_lo = scratch.bin_lo;
  std::vector<Eigen::Vector3d>& bin_hi = scratch.bin_hi;
  bin_lo.resize(bins.size());
  bin_hi.resize(bins.size());
  for (int b = 0; b < static_cast<int>(bins.size()); ++b) {
    bin_start[b] = bins[b].begin;
    // the box and the caps in locals: the stores into the scan arrays might alias them
    Eigen::Vector3d lo = ordered_p[space.items()[bins[b].begin]];
    Eigen::Vector3d hi = lo;
    double* caps = &bin_cap[static_cast<std::size_t>(b) * n_members];
    for (int s = bins[b].begin; s < bins[b].end; ++s) {
      const Eigen::Vector3d& p = ordered_p[space.items()[s]];
      const int c = order[space.items()[s]];
      const Voter& voter = voters[cast_voter[c]];
      const CompiledVote& vote = ism.votes[cast_vote[c]];
      const double top = topRating(voter.weight, simple);
      scan[s] = ScanVote{p, voter.weight, voter.member};
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      scan_cast[s] = c;
      scan_voter[s] = cast_voter[c];
      scan_self[s] = vote.self_vote ? 1 : 0;
      caps[voter.member] = std::max(caps[voter.member], top);
    }
    bin_lo[b] = lo;
    bin_hi[b] = hi;
  }
  bin_start[bins.size()] = n_voted;
}

// Every bin's votes grouped by voter and cut into chunks, with their candidate records.
void groupByVoter(const CompiledIsm& ism, const std::vector<Voter>& voters, bool simple,
                  double r_max, CastVotes& scratch) {
  const int n_voted = scratch.n_voted;
  const std::vector<int>& cast_voter = scratch.cast_voter;
  const std::vector<int>& cast_vote = scratch.cast_vote;
  const std::vector<VotingSpace::Bin>& bins = scratch.space.bins();
  const std::vector<int>& bin_start = scratch.bin_start;
  const std::vector<ScanVote>& scan = scratch.scan;
  const std::vector<int>& scan_cast = scratch.scan_cast;
  const std::vector<int>& scan_voter = scratch.scan_voter;
  std::vector<Candidate>& grouped_cands = atLeast(scratch.grouped_cands, n_voted);
  std::vector<VoterRun>& chunks = scratch.chunks;
  std::vector<BinGroup>& groups = scratch.groups;
  chunks.clear();
  groups.clear();
  std::vector<int>& bin_group_start = scratch.bin_group_start;
  bin_group_start.resize(bins.size() + 1);
  std::vector<int> first_pos(voters.size(), -1);  // per voter, -1 outside the current bin
  std::vector<int> run_size(voters.size());
  std::vector<int> run_fill(voters.size());
  std::vector<int> seen;
  {
    int fill = 0;
    for (int b = 0; b < static_cast<int>(bins.size()); ++b) {
      bin_group_start[b] = static_cast<int>(groups.size());
      seen.clear();
      for (int s = bin_start[b]; s < bin_start[b + 1]; ++s) {
        const int v = scan_voter[s];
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
        const int c = scan_cast[s];
        const Voter& voter = voters[cast_voter[c]];
        const int i = run_fill[cast_voter[c]]++;
        grouped_cands[i] =
            Candidate{scan[s].p, voter.weight, topRating(voter.weight, simple), cast_voter[c],
                      s,         cast_vote[c]};
      }
      for (const int v : seen) {
        const int end = run_fill[v];
        const int begin = end - run_size[v];
        BinGroup g;
        g.voter = v;
        g.chunk_begin = static_cast<int>(chunks.size());
        for (int first = begin; first < end; first += kChunkLength) {
          const int last = std::min(end, first + kChunkLength);
          const Candidate& c = grouped_cands[first];
          const CompiledVote& vote = ism.votes[c.vote];
          VoterRun chunk{first, last,      voters[v].member, c.top,       c.pos,
                         c.p,   c.p,       voters[v].p,      vote.rho_FO, vote.rho_FO,
                         0,     vote.d_FO, vote.d_FO};
          for (int i = first + 1; i < last; ++i) {
            const CompiledVote& other = ism.votes[grouped_cands[i].vote];
            chunk.extend(grouped_cands[i].p, other.d_FO, other.rho_FO);
          }
          // the group's bounds: the first chunk's, widened by the others (min and max do not
          // depend on the order)
          if (first == begin) {
            g.bounds = chunk;
          } else {
            g.bounds.merge(chunk);
          }
          chunk.finish(r_max);
          chunks.push_back(chunk);
        }
        g.chunk_end = static_cast<int>(chunks.size());
        groups.push_back(g);
        first_pos[v] = -1;
      }
    }
    bin_group_start[bins.size()] = static_cast<int>(groups.size());
  }
}

}  // namespace

CastVotes& threadCastVotes() {
  static thread_local CastVotes votes;
  return votes;
}

void castVotes(const CompiledIsm& ism, const std::vector<Voter>& voters, double sensitivity,
               bool simple, double r_max, CastVotes& out) {
  out.n_voted = 0;
  for (const Voter& voter : voters) out.n_voted += ism.members[voter.member].vote_count;
  orderOrigins(ism, voters, out);
  layOutScanOrder(ism, voters, sensitivity, simple, out);
  groupByVoter(ism, voters, simple, r_max, out);
}

}  // namespace asr::ism::detail
