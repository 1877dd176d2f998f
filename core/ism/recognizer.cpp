#include "core/ism/recognizer.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/ism/bin_search.h"
#include "core/ism/cast_votes.h"
#include "core/ism/compiled_model.h"

namespace asr::ism {
namespace {

using detail::BinBest;
using detail::BinSearch;
using detail::CastVotes;
using detail::CompiledIsm;
using detail::CompiledMember;
using detail::CompiledTree;
using detail::compileTree;
using detail::nearlyEqual;
using detail::Voter;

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
  // ISMs (docs/original-system.md, ISM levels), child by child in name order, each in grid order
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
  const bool simple = rater.type() == RaterType::Simple;
  CastVotes& votes = detail::threadCastVotes();
  detail::castVotes(ism, voters, params.sensitivity, simple, std::sqrt(rater.maxDistanceSquared()),
                    votes);
  voted_poses += votes.n_voted;

  // every bin's best origin is a result (4.4-4.5)
  BinSearch search(ism, voters, votes, rater, params.self_vote_check);
  BinBest best;
  std::vector<Result> out;
  for (int b = 0; b < static_cast<int>(votes.space.bins().size()); ++b) {
    if (!search.search(b, best)) continue;
    Result res;
    res.p = votes.scan[best.origin].p;
    res.q = detail::votedOrientation(ism, voters, votes, best.origin);
    res.confidence = best.confidence;
    res.weight = best.weight;
    for (const int v : best.voters) {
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
