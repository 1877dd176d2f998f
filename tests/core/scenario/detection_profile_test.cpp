#include "core/scenario/detection_profile.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace asr {
namespace {

TEST(DetectionProfile, NamesRoundTripAndUnknownOnesAreRefused) {
  for (DetectionProfile p : {DetectionProfile::Ideal, DetectionProfile::Original})
    EXPECT_EQ(parseDetectionProfile(toString(p)), p);
  EXPECT_EQ(detectionProfileNames(), (std::vector<std::string>{"ideal", "original"}));
  try {
    parseDetectionProfile("Original");
    FAIL() << "accepted a name that is no profile";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ideal or original"), std::string::npos) << e.what();
  }
}

TEST(DetectionProfile, IdealIsTheDefaultDetector) {
  const DetectionSimParams ideal = detectionSettings(DetectionProfile::Ideal);
  const DetectionSimParams defaults;
  EXPECT_EQ(ideal.profile, DetectionProfile::Ideal);
  EXPECT_EQ(defaults.profile, DetectionProfile::Ideal);
  EXPECT_EQ(ideal.frustum_mode, StereoMode::Both);
  EXPECT_EQ(ideal.min_inside_fraction, 0.5);
  EXPECT_EQ(ideal.position_noise_m, 0.0);
  EXPECT_EQ(ideal.orientation_noise_rad, 0.0);
  EXPECT_EQ(ideal.false_negative_rate, 0.0);
  EXPECT_EQ(ideal.false_positive_rate, 0.0);
  EXPECT_TRUE(keysOffProfile(defaults).empty());
}

TEST(DetectionProfile, OriginalIsTheOriginalSystemsRecogniser) {
  const DetectionSimParams ideal = detectionSettings(DetectionProfile::Ideal);
  const DetectionSimParams o = detectionSettings(DetectionProfile::Original);
  EXPECT_EQ(o.profile, DetectionProfile::Original);
  EXPECT_EQ(o.min_inside_fraction, 1.0);
  EXPECT_EQ(o.frustum_mode, StereoMode::Either);
  EXPECT_EQ(o.false_negative_rate, 0.1);
  EXPECT_EQ(o.position_noise_m, 0.01);
  EXPECT_EQ(o.orientation_noise_rad, 0.02);
  EXPECT_EQ(o.false_positive_rate, 0.0);
  EXPECT_EQ(o.favourable_angle_rad, ideal.favourable_angle_rad);  // 63.43 deg in both
  EXPECT_EQ(o.startup_s, ideal.startup_s);
  EXPECT_EQ(o.occlusion_points, ideal.occlusion_points);
  SimulationParams with_original;
  with_original.detection = o;
  EXPECT_TRUE(with_original.validate().empty());
}

TEST(DetectionProfile, KeysOffTheProfileAreNamedInTheSectionsOrder) {
  DetectionSimParams d = detectionSettings(DetectionProfile::Original);
  EXPECT_TRUE(keysOffProfile(d).empty());
  d.false_negative_rate = 0.0;
  d.frustum_mode = StereoMode::Both;
  EXPECT_EQ(keysOffProfile(d), (std::vector<std::string>{"frustum_mode", "false_negative_rate"}));
  // The same values are the ideal profile's frustum mode, but not the original's.
  d.profile = DetectionProfile::Ideal;
  EXPECT_EQ(keysOffProfile(d), (std::vector<std::string>{"min_inside_fraction", "position_noise",
                                                         "orientation_noise"}));
}

// What strategies may know of the detector comes from its settings, and only from them.
TEST(DetectionProfile, TheDetectorModelIsTheSettingsRule) {
  const DetectorModel ideal = detectorModelOf(detectionSettings(DetectionProfile::Ideal));
  EXPECT_EQ(ideal.min_inside_fraction, 0.5);
  EXPECT_EQ(ideal.frustum_mode, StereoMode::Both);
  EXPECT_EQ(ideal.miss_rate, 0.0);
  const DetectorModel original = detectorModelOf(detectionSettings(DetectionProfile::Original));
  EXPECT_EQ(original.min_inside_fraction, 1.0);
  EXPECT_EQ(original.frustum_mode, StereoMode::Either);
  EXPECT_EQ(original.miss_rate, 0.1);
}

}  // namespace
}  // namespace asr
