#include "core/scenario/detection_profile.h"

#include <stdexcept>

namespace asr {

const char* toString(DetectionProfile profile) {
  switch (profile) {
    case DetectionProfile::Ideal:
      return "ideal";
    case DetectionProfile::Original:
      return "original";
  }
  return "ideal";  // unreachable for valid enumerators
}

std::vector<std::string> detectionProfileNames() {
  return {toString(DetectionProfile::Ideal), toString(DetectionProfile::Original)};
}

DetectionProfile parseDetectionProfile(const std::string& name) {
  for (DetectionProfile p : {DetectionProfile::Ideal, DetectionProfile::Original})
    if (name == toString(p)) return p;
  throw std::invalid_argument("unknown detection profile '" + name +
                              "': expected ideal or original");
}

DetectionSimParams detectionSettings(DetectionProfile profile) {
  DetectionSimParams d;
  d.profile = profile;
  if (profile == DetectionProfile::Original) {
    d.min_inside_fraction = 1.0;
    d.frustum_mode = StereoMode::Either;
    d.false_negative_rate = 0.1;
    d.position_noise_m = 0.01;
    d.orientation_noise_rad = 0.02;
  }
  return d;
}

std::vector<std::string> keysOffProfile(const DetectionSimParams& d) {
  const DetectionSimParams p = detectionSettings(d.profile);
  std::vector<std::string> keys;
  auto check = [&](bool same, const char* key) {
    if (!same) keys.emplace_back(key);
  };
  check(d.frustum_mode == p.frustum_mode, "frustum_mode");
  check(d.startup_s == p.startup_s, "startup_time");
  check(d.favourable_angle_rad == p.favourable_angle_rad, "favourable_angle");
  check(d.min_inside_fraction == p.min_inside_fraction, "min_inside_fraction");
  check(d.occlusion_points == p.occlusion_points, "occlusion_points");
  check(d.min_visible_fraction == p.min_visible_fraction, "min_visible_fraction");
  check(d.position_noise_m == p.position_noise_m, "position_noise");
  check(d.orientation_noise_rad == p.orientation_noise_rad, "orientation_noise");
  check(d.false_negative_rate == p.false_negative_rate, "false_negative_rate");
  check(d.false_positive_rate == p.false_positive_rate, "false_positive_rate");
  return keys;
}

DetectorModel detectorModelOf(const DetectionSimParams& d) {
  return {d.min_inside_fraction, d.frustum_mode, d.false_negative_rate};
}

}  // namespace asr
