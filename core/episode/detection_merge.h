#pragma once
// Repeated detections of one object merged into its estimate, as the original's world model
// clusters found objects within 0.02 m and 0.1 rad (docs/original-system.md, World model
// viewports). A detection of an object found before that lies within both of its estimate
// is averaged into it (a running mean of positions, orientations by slerp with weight
// 1 / count), so pose noise averages out as views repeat; a detection beyond them is a
// different cluster and leaves the estimate as it is (the first cluster stays the object).

#include "core/episode/robot_interface.h"

namespace asr {

inline constexpr double kMergeDistance = 0.02;  // m
inline constexpr double kMergeAngle = 0.1;      // rad

struct ObjectEstimate {
  Detection estimate;  // the merged pose
  int detections = 1;  // merged into it so far
};

// Merges `d` (of the estimate's object) when it lies within kMergeDistance and kMergeAngle of the
// estimate; returns whether it did. Throws std::invalid_argument for another object's detection.
bool mergeDetection(ObjectEstimate& e, const Detection& d);

}  // namespace asr
