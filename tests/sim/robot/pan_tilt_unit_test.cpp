#include "sim/robot/pan_tilt_unit.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace asr::sim {
namespace {

PanTiltUnit limits() {
  PanTiltUnit p;
  p.pan_min = -0.35, p.pan_max = 0.35;
  p.tilt_min = -0.8, p.tilt_max = 0.45;
  p.pan_speed = 0.5, p.tilt_speed = 1.0;
  return p;
}

TEST(PanTiltDrive, ClampsTargetsAtItsLimits) {
  PanTiltDrive ptu(limits(), PanTilt{});
  ptu.moveTo(PanTilt{1.2, -2.0});
  EXPECT_DOUBLE_EQ(ptu.current().pan, 0.35);
  EXPECT_DOUBLE_EQ(ptu.current().tilt, -0.8);
  ptu.moveTo(PanTilt{-1.2, 2.0});
  EXPECT_DOUBLE_EQ(ptu.current().pan, -0.35);
  EXPECT_DOUBLE_EQ(ptu.current().tilt, 0.45);
}

TEST(PanTiltDrive, AStartBeyondTheLimitsIsClamped) {
  const PanTiltDrive ptu(limits(), PanTilt{0.5, -1.0});
  EXPECT_DOUBLE_EQ(ptu.current().pan, 0.35);
  EXPECT_DOUBLE_EQ(ptu.current().tilt, -0.8);
}

TEST(PanTiltDrive, BothAxesTurnAtOnceSoTheSlowerOneDecides) {
  PanTiltDrive ptu(limits(), PanTilt{});
  EXPECT_DOUBLE_EQ(ptu.moveTo(PanTilt{0.3, 0.2}), 0.6);       // pan 0.3 / 0.5 > tilt 0.2 / 1.0
  EXPECT_DOUBLE_EQ(ptu.moveTo(PanTilt{0.3, -0.6}), 0.8);      // tilt 0.8 / 1.0
  EXPECT_DOUBLE_EQ(ptu.durationTo(PanTilt{5.0, -0.6}), 0.1);  // only to the limit 0.35
  EXPECT_DOUBLE_EQ(ptu.moveTo(ptu.current()), 0.0);
}

TEST(PanTiltDrive, RejectsInvertedLimitsAndZeroSpeed) {
  PanTiltUnit p = limits();
  p.pan_min = 0.5;
  EXPECT_THROW(PanTiltDrive(p, PanTilt{}), std::invalid_argument);
  p = limits();
  p.tilt_speed = 0;
  EXPECT_THROW(PanTiltDrive(p, PanTilt{}), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
