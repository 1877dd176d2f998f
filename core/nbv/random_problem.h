#pragma once
// Seeded random NBV problems for tests and benchmarks: a C2-like room (10 m x 10 m, walls and
// tables in an occupancy grid) with clusters of predicted poses of missing objects around the
// tables, each type with a fan of lines of sight. Same seed, same problem, on every platform
// (std::mt19937_64 with the draws of core/common/random.h).

#include <cstdint>

#include "core/nbv/nbv_estimator.h"

namespace asr::nbv {

struct RandomProblemSpec {
  int objects = 6;   // missing objects (one type each)
  int poses = 2000;  // predicted poses over all objects
  int min_lines = 8, max_lines = 18;
  double room = 10.0;  // m, square room
  int tables = 3;
  double cluster_spread = 0.25;  // m, half-width of a pose cluster
  double map_resolution = 0.05;  // m
};

// The "c2-like" spec above.
RandomProblemSpec c2LikeSpec();

NbvProblem randomProblem(const RandomProblemSpec& spec, std::uint64_t seed);

}  // namespace asr::nbv
