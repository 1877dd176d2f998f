#pragma once
// What a strategy may know of its own detector (docs/strategies.md, "The detector"): the rule by
// which it reports an object and how often it misses one. Knowledge of the sensor, not of the
// world: the driver derives it from the simulated detector's settings (detectorModelOf,
// core/scenario/detection_profile.h), so each value keeps its one source there.

#include "core/geometry/stereo_frustum.h"

namespace asr {

struct DetectorModel {
  double min_inside_fraction = 0.5;            // share of a box's corners needed in a frustum
  StereoMode frustum_mode = StereoMode::Both;  // which cameras must see it
  double miss_rate = 0.0;                      // chance a visible object is not reported, per look
};

}  // namespace asr
