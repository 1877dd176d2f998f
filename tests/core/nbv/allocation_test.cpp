// #4 asks for no heap allocation per rated candidate. This file replaces the global operator
// new of the core test program with one that counts, so the tests below can see every
// allocation made through new (std::vector and the other standard containers included; none of
// the NBV code uses Eigen's dynamic-size types, which would call malloc directly).
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "core/nbv/nbv_estimator.h"
#include "core/nbv/position_rater.h"
#include "core/nbv/random_problem.h"
#include "core/nbv/view_index.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace asr::nbv {
namespace {

long allocationsDuring(const auto& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}

TEST(NbvAllocation, RatingAPositionAgainAllocatesNothing) {
  const NbvProblem pb = randomProblem(c2LikeSpec(), 3);
  const ViewIndex index(pb.params);
  PositionRater rater(pb.poses, pb.target_types, index, pb.params);
  PositionRater::Scratch scratch(rater);
  PositionRating out;
  std::vector<Eigen::Vector2d> positions;
  for (const PredictedPose& p : pb.poses.poses())
    positions.emplace_back(p.X_WB.translation().x() + 0.8, p.X_WB.translation().y() - 0.5);
  // The first pass grows the buffers to the largest position's needs.
  int rated = 0;
  for (const auto& xy : positions) rated += rater.rate(xy, scratch, out) ? 1 : 0;
  ASSERT_GT(rated, 100);
  EXPECT_EQ(allocationsDuring([&] {
              for (const auto& xy : positions) rater.rate(xy, scratch, out);
            }),
            0);
}

TEST(NbvAllocation, AnEstimateAllocatesFarLessThanOncePerCandidate) {
  const NbvProblem pb = randomProblem(c2LikeSpec(), 3);
  const ViewIndex index(pb.params);
  NbvResult result;
  const long allocations = allocationsDuring([&] { result = estimateNbv(pb, index); });
  ASSERT_TRUE(result.found);
  ASSERT_GT(result.candidates_rated, 10'000u);
  // What is left is per estimate (the rater's pose arrays) and per step (the step's record and
  // the buffers growing geometrically), not per candidate.
  EXPECT_LT(allocations * 100, static_cast<long>(result.candidates_rated))
      << allocations << " allocations for " << result.candidates_rated << " candidates";
}

}  // namespace
}  // namespace asr::nbv
