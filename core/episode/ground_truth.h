#pragma once
// The episode's ground truth: every object of the constellation where it truly stands. The
// driver (sim) makes it from the scenario; it scores answers (core/episode/score.h) and is the
// one door through which an oracle strategy sees the world (core/strategies/registry.h).

#include <vector>

#include "core/episode/robot_interface.h"

namespace asr {

struct GroundTruth {
  std::vector<Detection> objects;  // the constellation's objects, true poses X_WO
};

}  // namespace asr
