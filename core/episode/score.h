#pragma once
// How an episode's answer compares with the ground truth (docs/strategies.md, "Score"). Made by
// the driver, which holds the truth, after the episode ended: never by, or visible to, the
// strategy.

#include "core/episode/answer.h"
#include "core/episode/ground_truth.h"

namespace asr {

// An answered object counts as found when it is an object of the truth and its estimate lies
// within this distance of the true position (m): generous beside the detector's noise, tight
// beside the spacing of the objects on a table.
inline constexpr double kScoreDistance = 0.1;

struct Score {
  int objects_total = 0;      // objects of the truth
  int objects_found = 0;      // answered, of the truth, within kScoreDistance
  int objects_misplaced = 0;  // answered, of the truth, farther than that
  int objects_false = 0;      // answered but not of the truth (false detections)
  int scenes_complete = 0;    // scenes the answer calls complete
};

Score scoreAnswer(const Answer& answer, const GroundTruth& truth);

}  // namespace asr
