#pragma once
// The episode's ground truth: every object of the constellation where it truly stands. The
// driver (sim) makes it from the scenario; it scores answers (core/episode/score.h) and is the
// one door through which an oracle strategy sees the world (core/strategies/registry.h).

#include <functional>
#include <string>
#include <vector>

#include "core/episode/robot_interface.h"

namespace asr {

struct GroundTruth {
  std::vector<Detection> objects;  // the constellation's objects, true poses X_WO
  // The scenes the constellation holds (Constellation::present_scenes), by scene model name:
  // what a strategy's presence beliefs are scored against (core/evaluation/scene_presence.h).
  std::vector<std::string> present_scenes;
  // The objects the detector reports from a configuration when it neither errs nor misses (the
  // simulated detector's visibility rule): what an oracle plans with. Unset: not known.
  std::function<std::vector<ObjectId>(const RobotConfiguration&)> visible_from;
  double detection_startup_s = 0;  // the detector's fixed time per request, s
};

}  // namespace asr
