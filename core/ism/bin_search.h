#pragma once
// The search of one bin of an ISM's voting grid for its best origin (paper Sec. IV-C;
// docs/original-system.md, ISM bin search): each vote of the bin is tried as the scene reference's
// pose, every other member contributes its best vote in the 3x3x3 neighbourhood whose
// back-projection agrees, and the origin with the highest confidence wins (ties: the first in
// origin order).
//
// Exact shortcuts, none of which changes a result: an origin whose upper bound cannot beat the
// bin's best is skipped; the neighbourhood is searched run by run of one voter's votes (VoterRun),
// skipping runs whose bounds rule out an accepted or better vote. (A direct scan of every
// neighbourhood vote for small bins was dropped: the runs, built from groups made once per ISM,
// were faster on story_1 for every bin size.)
// Internal to the recogniser.

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/ism/cast_votes.h"
#include "core/ism/compiled_model.h"
#include "core/ism/rater.h"

namespace asr::ism::detail {

// The best origin of a bin and the votes that support it.
struct BinBest {
  int origin = -1;  // scan position of the origin's vote
  double confidence = 0;
  double weight = 0;        // unnormalised: the origin's weight plus the best rated votes
  std::vector<int> voters;  // per member the voter of its best vote (the origin's own), or -1
};

class BinSearch {
 public:
  // Reads `votes` (cast for `voters` in `ism`) and keeps references to all arguments.
  BinSearch(const CompiledIsm& ism, const std::vector<Voter>& voters, const CastVotes& votes,
            const Rater& rater, bool self_vote_check);

  // The best origin of bin b into `out`; false when the bin has none (every origin skipped).
  bool search(int b, BinBest& out);

 private:
  // The 3x3x3 neighbourhood of bin b as ranges of scan positions and of bins.
  void gatherNeighbourhood(int b);
  // Joins the neighbourhood's groups into runs, one per voter (see search()).
  void buildRuns(int b);
  // Per member the highest rating any of its neighbourhood votes can get.
  void computeCaps();
  // Whether the self-vote check rejects origin o (not a self-vote, and one lies in its sphere).
  bool selfVoteRejects(int o) const;
  // The same run by run; false when the origin cannot beat `bin_best` (it is then dropped).
  bool searchRuns(int o, const Eigen::Quaterniond& origin_q, const Eigen::Matrix3d& R_origin,
                  double bin_best);

  const CompiledIsm& ism_;
  const std::vector<Voter>& voters_;
  const CastVotes& votes_;
  const Rater& rater_;
  const bool self_vote_check_;
  const bool simple_;
  const int n_members_;
  const double r2_;       // squared back-projection tolerance (√3/2·b)²
  const double r_max_;    // √3/2·b
  const double r_cull2_;  // (r_max + kCullMargin)², for the culling tests

  std::vector<std::pair<int, int>> ranges_;      // the neighbourhood as ranges of scan positions
  std::vector<std::pair<int, int>> bin_ranges_;  // ... and as ranges of bins
  std::vector<int> nb_groups_;                   // the neighbourhood's groups, in bin order
  std::vector<int> run_groups_;                  // the same, voter by voter in run order
  std::vector<VoterRun> runs_;                   // one per voter in the neighbourhood
  // the chunks of run r: run_chunks_[runs_[r - 1].chunk_end, runs_[r].chunk_end)
  std::vector<int> run_chunks_;
  std::vector<int> run_begin_;  // member m's runs: runs_[run_begin_[m], run_begin_[m + 1])
  // per voter while runs are built: first scan position (-1 when not in the neighbourhood),
  // number of groups, fill position
  std::vector<int> first_pos_, run_size_, run_fill_;
  std::vector<int> seen_;
  std::vector<double> cap_;  // per member, computeCaps()
  // per member, for the origin being tried: best rating, its voter (-1: none), scan position
  std::vector<double> best_;
  std::vector<int> best_voter_, best_pos_;
  std::vector<char> searched_;
  std::vector<int> member_order_;  // the members in the order the run search tries them
};

}  // namespace asr::ism::detail
