// Rating allocates nothing per candidate (docs/nbv.md). This file replaces the global operator
// new of the core test program with one that counts, so the tests below can see every
// allocation made through new (std::vector and the other standard containers included; none of
// the NBV code uses Eigen's dynamic-size types, which would call malloc directly).
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "core/nbv/nbv_estimator.h"
#include "core/nbv/position_rater.h"
#include "core/nbv/random_problem.h"
#include "core/nbv/view_index.h"

namespace {
std::atomic<long> g_allocations{0};

// Every replaceable form of operator new and delete is replaced, so each allocation is counted
// and memory from one allocator is never freed by another (a sanitizer checks that pairing, and
// the standard library uses the nothrow and aligned forms, e.g. std::stable_sort's buffer).
void* countedAlloc(std::size_t size, std::size_t alignment) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  if (alignment <= alignof(std::max_align_t)) return std::malloc(size);
  return std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
}
void* countedAllocOrThrow(std::size_t size, std::size_t alignment) {
  if (void* p = countedAlloc(size, alignment)) return p;
  throw std::bad_alloc();
}
std::size_t alignmentOf(std::align_val_t a) { return static_cast<std::size_t>(a); }
}  // namespace

void* operator new(std::size_t n) { return countedAllocOrThrow(n, 0); }
void* operator new[](std::size_t n) { return countedAllocOrThrow(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  return countedAllocOrThrow(n, alignmentOf(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return countedAllocOrThrow(n, alignmentOf(a));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return countedAlloc(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return countedAlloc(n, 0); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return countedAlloc(n, alignmentOf(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return countedAlloc(n, alignmentOf(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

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
