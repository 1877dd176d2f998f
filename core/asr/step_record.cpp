#include "core/asr/step_record.h"

#include "core/geometry/stereo_frustum.h"

namespace asr {

std::vector<std::uint8_t> posesSeenFromNbv(const nbv::PredictedPoses& poses,
                                           const nbv::NbvResult& nbv,
                                           const nbv::NbvParameters& params) {
  std::vector<std::uint8_t> seen(poses.size(), 0);
  if (!nbv.found) return seen;
  const StereoFrustum frustum(nbv.best.X_WP, params.mount.stereo_baseline, params.frustum);
  for (std::size_t i = 0; i < poses.size(); ++i)
    seen[i] = frustum.contains(poses.poses()[i].X_WB.translation(), params.stereo_mode) ? 1 : 0;
  return seen;
}

}  // namespace asr
