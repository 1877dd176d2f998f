#pragma once
// The direction relation heuristic of the original tree builder (docs/original-system.md,
// ISM tree building, DirectionRelationHeuristic): finds the pair of tracks whose direction towards
// each other, seen in the frame of one of them, stays the most stable over the demonstration.

#include <optional>
#include <vector>

#include "core/ism/ism_learner.h"

namespace asr::ism {

struct DirectionRelationParams {
  double static_break_ratio = 0.01;  // a pair is a candidate if breaks < common * ratio
  double together_ratio = 0.90;      // minimum fraction of time steps both tracks are present
  double max_angle_deviation = 0.7853981633974483;  // rad (45°): direction change = one break
};

struct RelationCluster {
  int first = -1;  // track indices, first < second
  int second = -1;
  double confidence = 0.0;  // 1 - breaks / common
  double distance = 0.0;    // mean distance (m) over the common time steps
};

// The number of direction breaks of B seen from A (v_t = R_A^T (p_B - p_A) over the common
// time steps; a break when v_t deviates from the current reference direction by more than
// max_angle_deviation, which then becomes the new reference) and the common count.
struct DirectionBreaks {
  int common = 0;
  int breaks = 0;
  double mean_distance = 0.0;
};
DirectionBreaks directionBreaks(const PoseSequence& a, const PoseSequence& b,
                                double max_angle_deviation);

// The best cluster of two tracks, or nullopt when no pair is a candidate. For each ordered pair
// (A, B): skipped when the common time steps are fewer than together_ratio times the
// demonstration length (or none); a candidate when breaks < common * static_break_ratio. For each
// A the candidate B with the smallest mean distance wins (ties: lower index). Among the winners
// the highest confidence is chosen, ties to the smaller distance, then to the lower A. The
// caller decides on acceptance (the original: confidence > 0.7).
std::optional<RelationCluster> findDirectionRelation(const std::vector<MemberTrack>& tracks,
                                                     const DirectionRelationParams& params);

}  // namespace asr::ism
