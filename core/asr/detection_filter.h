#pragma once
// Detections a robot can trust (paper Fig. 7, 4: a "false detection ... discarded as not in
// frustum"): a detected object must lie in the view pair that looked for it, the centre or a
// corner of its box inside the left or the right camera's frustum. A true detection always
// passes, since the detector sees at least half the corners of its box in a camera
// (docs/simulator.md, "Detection"); a false positive or a pose thrown out of the view by noise
// does not.

#include <string>
#include <vector>

#include "core/episode/identity_catalogue.h"
#include "core/episode/robot_interface.h"
#include "core/geometry/frustum.h"
#include "core/robot/kinematics.h"

namespace asr {

struct FilteredDetections {
  std::vector<Detection> kept;      // in the order given
  std::vector<Detection> rejected;  // outside both frustums
};

FilteredDetections keepInViewPair(const std::vector<Detection>& detections,
                                  const CameraPoses& cameras, const FrustumParams& frustum,
                                  const IdentityCatalogue& catalogue);

// "; rejected type/id outside the view pair" (every rejected one), or "" when none was.
std::string rejectionNote(const FilteredDetections& filtered, const IdentityCatalogue& catalogue);

}  // namespace asr
