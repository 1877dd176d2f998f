#pragma once
// The votes of one ISM for one recognition call (paper Sec. IV-A; docs/original-system.md, ISM
// voting space): every voter casts every vote of its member, the votes are ordered as the original
// tries them as origins, binned in the voxel grid of edge b, and laid out in scan order with what
// the bin search (bin_search.h) reads: per vote its candidate record, per bin its range, box and
// rating caps, and per bin its votes grouped by voter and cut into chunks with bounds (VoterRun).
// Internal to the recogniser.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/ism/compiled_model.h"
#include "core/ism/voter_run.h"
#include "core/ism/voting_space.h"

namespace asr::ism::detail {

// An object voting in one ISM: a real input object or a result of a child ISM (ISM levels).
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

// The votes of one voter in one bin (BinGroup::bounds), cut into chunks.
struct BinGroup {
  int voter = -1;
  int chunk_begin = 0;  // its chunks are chunks[chunk_begin, chunk_end)
  int chunk_end = 0;
  VoterRun bounds;  // of all its votes
};

// All arrays of one ISM's votes. Kept per thread between calls (threadCastVotes): an ISM of a
// story_1 tree casts up to ~40,000 votes, and fresh arrays of that size cost more in page faults
// and construction than in use. Sizes only grow; the first n_voted elements are valid.
struct CastVotes {
  int n_voted = 0;
  // in cast order (voter by voter)
  std::vector<int> cast_voter;
  std::vector<int> cast_vote;              // index into the ISM's votes
  std::vector<double> cast_weight;         // the voter's weight
  std::vector<int> by_weight;              // cast indices sorted by descending weight
  std::vector<int> order;                  // cast index of the i-th vote in origin order
  std::vector<Eigen::Vector3d> ordered_p;  // voted reference positions, in origin order
  VotingSpace space{1.0};
  // In scan order: bins ascending by (x, y, z), within a bin in origin order. A 3x3x3
  // neighbourhood read bin by bin (dx, dy, dz ascending) visits its votes in this order, so a
  // bin's votes are one range of these arrays and a neighbourhood is nine ranges (the three
  // bins along z are adjacent in the order). Positions in it decide ties like the original's scan.
  std::vector<ScanVote> scan;   // hot part: read for every neighbourhood vote
  std::vector<int> scan_cast;   // the vote's cast index
  std::vector<int> scan_voter;  // its voter
  std::vector<char> scan_self;  // self-vote flag
  // per bin: its votes scan[bin_start[b], bin_start[b + 1])
  std::vector<int> bin_start;
  // per bin and member the highest rating one of its votes can get (0 when none)
  std::vector<double> bin_cap;
  // per bin the box of its voted positions, which are also its origins
  std::vector<Eigen::Vector3d> bin_lo, bin_hi;
  // Every bin's votes grouped by voter (voters in order of their first vote, scan order within a
  // group), each group cut into chunks of at most kChunkLength consecutive votes. Built once and
  // shared by the 27 neighbourhoods a bin belongs to; a neighbourhood joins its voters' groups
  // into runs. The candidates bin by bin, group by group:
  std::vector<Candidate> grouped_cands;  // what the back-projection test reads
  std::vector<VoterRun> chunks;
  std::vector<BinGroup> groups;
  std::vector<int> bin_group_start;  // bin b's groups: groups[bin_group_start[b], ... [b + 1])
};

// The reference orientation that the vote at scan position s votes for (Sec. IV-A: q_F = q_o q_oF).
// Computed when asked: most votes are never tried as origins.
inline Eigen::Quaterniond votedOrientation(const CompiledIsm& ism, const std::vector<Voter>& voters,
                                           const CastVotes& votes, int s) {
  return voters[votes.scan_voter[s]].q * ism.votes[votes.cast_vote[votes.scan_cast[s]]].q_OF;
}

// The calling thread's arrays.
CastVotes& threadCastVotes();

// Casts, orders, bins and groups the votes of `voters` (non-empty) in `ism` into `out`, for bins
// of edge `sensitivity`; `simple` selects SimpleRater's rating caps, r_max = √3/2·b the
// back-projection tolerance.
void castVotes(const CompiledIsm& ism, const std::vector<Voter>& voters, double sensitivity,
               bool simple, double r_max, CastVotes& out);

}  // namespace asr::ism::detail
