#include "core/ism/cast_votes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/ism/compiled_model.h"
#include "tests/core/ism/three_object_scene.h"

namespace asr::ism::detail {
namespace {

constexpr double kBin = 0.1;  // m
constexpr int kSteps = 30;    // time steps: chunks of 8 get cut, votes spread over several bins

// Object o at time step t: three objects drifting apart over a few decimetres, so the votes of
// one voter fall into several bins and a bin holds votes of several voters.
Pose3 objectPose(int o, int t) {
  const double drift = 0.01 * t;
  switch (o) {
    case 0:
      return makePlanarPose(1.0 + drift, 2.0, 0.2 + 0.02 * t, 0.75);
    case 1:
      return makePlanarPose(1.3, 2.1 + drift, 0.9, 0.75);
    default:
      return makePose(Eigen::Vector3d(0.8, 1.7 - drift, 0.9),
                      Eigen::Quaterniond(Eigen::AngleAxisd(0.5 + 0.01 * t,
                                                           Eigen::Vector3d(1, 1, 0).normalized())));
  }
}

CompiledIsm compiledScene() {
  const SceneModelSet models = threeObjectModel(kSteps, objectPose);
  return compileTree(models, models.scenes[0]).isms[0];
}

// The voters as the recogniser makes them: one per input object (two instances of A at
// different places, so a member has several voters), with the given weights.
std::vector<Voter> votersOf(const std::vector<double>& weights) {
  std::vector<Voter> voters;
  const std::vector<std::pair<int, Pose3>> objects = {
      {0, objectPose(0, 5)}, {1, objectPose(1, 5)}, {2, objectPose(2, 5)}, {0, objectPose(0, 20)}};
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto& [member, X_WO] = objects[i];
    const Eigen::Quaterniond q(X_WO.linear());
    voters.push_back(Voter{X_WO.translation(), q, q.toRotationMatrix(), weights[i], member,
                           static_cast<int>(i), -1});
  }
  return voters;
}

// The original's origin order (docs/original-system.md, ISM voting space): vote records sorted by
// descending weight with std::sort, then stably by the member's rank.
std::vector<int> originalOrder(const CompiledIsm& ism, const std::vector<Voter>& voters) {
  struct Record {
    double weight;
    int cast;
  };
  std::vector<Record> records;
  for (const Voter& v : voters)
    for (int k = 0; k < ism.members[v.member].vote_count; ++k)
      records.push_back({v.weight, static_cast<int>(records.size())});
  std::sort(records.begin(), records.end(),
            [](const Record& a, const Record& b) { return a.weight > b.weight; });
  std::vector<int> member_of;
  for (const Voter& v : voters)
    for (int k = 0; k < ism.members[v.member].vote_count; ++k) member_of.push_back(v.member);
  std::stable_sort(records.begin(), records.end(), [&](const Record& a, const Record& b) {
    return ism.members[member_of[a.cast]].rank < ism.members[member_of[b.cast]].rank;
  });
  std::vector<int> order;
  for (const Record& r : records) order.push_back(r.cast);
  return order;
}

class CastVotesTest : public ::testing::TestWithParam<std::vector<double>> {
 protected:
  // The votes of the scene's ISM for voters of the parameter's weights.
  void SetUp() override {
    ism = compiledScene();
    voters = votersOf(GetParam());
    castVotes(ism, voters, kBin, true, std::sqrt(3.0) / 2 * kBin, votes);
  }
  CompiledIsm ism;
  std::vector<Voter> voters;
  CastVotes votes;
};

TEST_P(CastVotesTest, OriginOrderIsTheOriginalsSortOfVoteRecords) {
  const std::vector<int> expected = originalOrder(ism, voters);
  ASSERT_EQ(votes.n_voted, static_cast<int>(expected.size()));
  EXPECT_TRUE(std::equal(expected.begin(), expected.end(), votes.order.begin()));
}

TEST_P(CastVotesTest, ScanOrderBinsAndGroupsAreConsistent) {
  const int n = votes.n_voted;
  const auto& bins = votes.space.bins();
  ASSERT_GT(bins.size(), 3u);
  ASSERT_EQ(votes.bin_start.size(), bins.size() + 1);
  EXPECT_EQ(votes.bin_start.back(), n);

  // per scan position the candidate that records it; every position has exactly one
  std::vector<int> candidate_of(n, -1);
  for (int i = 0; i < n; ++i) {
    const int pos = votes.grouped_cands[i].pos;
    ASSERT_GE(pos, 0);
    ASSERT_LT(pos, n);
    EXPECT_EQ(candidate_of[pos], -1) << "two candidates record scan position " << pos;
    candidate_of[pos] = i;
  }
  for (std::size_t b = 0; b < bins.size(); ++b) {
    if (b > 0) {
      const Eigen::Vector3i& p = bins[b - 1].coords;
      const Eigen::Vector3i& c = bins[b].coords;
      EXPECT_TRUE(std::lexicographical_compare(p.data(), p.data() + 3, c.data(), c.data() + 3));
    }
    for (int s = votes.bin_start[b]; s < votes.bin_start[b + 1]; ++s) {
      // the vote lies in its bin and box, and its record points back to it
      const Eigen::Vector3d& p = votes.scan[s].p;
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(discretizeToBin(p[a], kBin), bins[b].coords[a]);
        EXPECT_LE(votes.bin_lo[b][a], p[a]);
        EXPECT_GE(votes.bin_hi[b][a], p[a]);
      }
      const int i = candidate_of[s];
      ASSERT_GE(i, 0);
      const Candidate& cand = votes.grouped_cands[i];
      EXPECT_EQ(cand.pos, s);
      EXPECT_EQ(cand.voter, votes.scan_voter[s]);
      EXPECT_EQ(cand.p, p);
      EXPECT_EQ(votes.scan_cast[s], votes.order[votes.space.items()[s]]);
      // the bin's cap of the member bounds its votes' ratings
      EXPECT_GE(votes.bin_cap[b * ism.members.size() + votes.scan[s].member], cand.top);
    }
    // the bin's groups hold exactly its votes, voter by voter, each cut into chunks of <= 8
    int covered = 0;
    for (int g = votes.bin_group_start[b]; g < votes.bin_group_start[b + 1]; ++g) {
      const BinGroup& group = votes.groups[g];
      for (int h = group.chunk_begin; h < group.chunk_end; ++h) {
        const VoterRun& chunk = votes.chunks[h];
        EXPECT_LE(chunk.end - chunk.begin, 8);
        EXPECT_GT(chunk.end, chunk.begin);
        for (int i = chunk.begin; i < chunk.end; ++i) {
          const Candidate& cand = votes.grouped_cands[i];
          EXPECT_EQ(cand.voter, group.voter);
          EXPECT_GE(cand.pos, votes.bin_start[b]);
          EXPECT_LT(cand.pos, votes.bin_start[b + 1]);
          const Eigen::Vector3d& d_FO = ism.votes[cand.vote].d_FO;
          const double rho = d_FO.norm();
          EXPECT_LE(chunk.rho_min, rho);
          EXPECT_GE(chunk.rho_max, rho);
          for (int a = 0; a < 3; ++a) {
            EXPECT_LE(chunk.lo[a], cand.p[a]);
            EXPECT_GE(chunk.hi[a], cand.p[a]);
            EXPECT_LE(chunk.d_lo[a], d_FO[a]);
            EXPECT_GE(chunk.d_hi[a], d_FO[a]);
            EXPECT_LE(group.bounds.lo[a], cand.p[a]);
            EXPECT_GE(group.bounds.hi[a], cand.p[a]);
          }
          if (i > chunk.begin) {
            EXPECT_LT(votes.grouped_cands[i - 1].pos, cand.pos);
          }
        }
        covered += chunk.end - chunk.begin;
      }
    }
    EXPECT_EQ(covered, votes.bin_start[b + 1] - votes.bin_start[b]);
  }
}

// Equal weights (the leaf ISMs: every voter an input object) take the sort without look-ups;
// mixed weights (sub-scene results as voters) the one by weight.
INSTANTIATE_TEST_SUITE_P(Weights, CastVotesTest,
                         ::testing::Values(std::vector<double>{1, 1, 1, 1},
                                           std::vector<double>{1, 2.5, 1, 2.5},
                                           std::vector<double>{3, 1, 2, 0.5}));

}  // namespace
}  // namespace asr::ism::detail
