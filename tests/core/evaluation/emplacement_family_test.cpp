#include "core/evaluation/emplacement_family.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angles.h"

namespace asr::evaluation {
namespace {

TEST(EmplacementFamily, NamesRoundTrip) {
  for (Family f : {Family::Start, Family::Shift, Family::Group, Family::Rotate, Family::Drop,
                   Family::Blind, Family::Presence})
    EXPECT_EQ(parseFamily(toString(f)), f);
  EXPECT_EQ(parseFamily("drop"), Family::Drop);
  EXPECT_EQ(parseFamily("blind"), Family::Blind);
  EXPECT_EQ(parseFamily("presence"), Family::Presence);
  EXPECT_FALSE(parseFamily("shuffle"));
  EXPECT_FALSE(parseFamily("Shift"));
}

TEST(EmplacementFamily, DefaultsAreTheDocumentedOnes) {
  EXPECT_DOUBLE_EQ(defaultAmplitude(Family::Shift).shift_m, 0.04);
  EXPECT_DOUBLE_EQ(defaultAmplitude(Family::Shift).turn_max_rad, degToRad(10));
  EXPECT_DOUBLE_EQ(defaultAmplitude(Family::Group).shift_m, 0.15);
  EXPECT_DOUBLE_EQ(defaultAmplitude(Family::Group).turn_max_rad, degToRad(25));
  EXPECT_DOUBLE_EQ(defaultAmplitude(Family::Rotate).shift_m, 0.0);
  EXPECT_DOUBLE_EQ(defaultAmplitude(Family::Rotate).turn_min_rad, degToRad(10));
  EXPECT_DOUBLE_EQ(defaultAmplitude(Family::Rotate).turn_max_rad, degToRad(20));
  EXPECT_DOUBLE_EQ(defaultAmplitude(Family::Start).shift_m, 0.0);
  EXPECT_DOUBLE_EQ(defaultAmplitude(Family::Start).turn_max_rad, 0.0);
}

TEST(EmplacementFamily, MagnitudeScalesEveryAmplitude) {
  const FamilyAmplitude a = amplitudeAt(Family::Group, 2.0);
  EXPECT_DOUBLE_EQ(a.shift_m, 0.30);
  EXPECT_DOUBLE_EQ(a.turn_max_rad, degToRad(50));
  const FamilyAmplitude r = amplitudeAt(Family::Rotate, 0.5);
  EXPECT_DOUBLE_EQ(r.turn_min_rad, degToRad(5));
  EXPECT_DOUBLE_EQ(r.turn_max_rad, degToRad(10));
}

TEST(EmplacementFamily, MagnitudesOutOfRangeAreRejected) {
  EXPECT_FALSE(magnitudeError(Family::Shift, 0.0));
  EXPECT_FALSE(magnitudeError(Family::Shift, kMaxMagnitude));
  EXPECT_TRUE(magnitudeError(Family::Shift, -0.1));
  EXPECT_TRUE(magnitudeError(Family::Group, 4.01));
  EXPECT_TRUE(magnitudeError(Family::Rotate, NAN));
  EXPECT_TRUE(magnitudeError(Family::Rotate, INFINITY));
  EXPECT_FALSE(magnitudeError(Family::Start, 0.0));
  EXPECT_TRUE(magnitudeError(Family::Start, 1.0));
  EXPECT_EQ(defaultMagnitude(Family::Start), 0.0);
  EXPECT_EQ(defaultMagnitude(Family::Rotate), 1.0);
}

TEST(EmplacementFamily, BlindTakesOnlyZeroAndDropAShare) {
  EXPECT_FALSE(magnitudeError(Family::Blind, 0.0));
  EXPECT_TRUE(magnitudeError(Family::Blind, 1.0));
  EXPECT_EQ(defaultMagnitude(Family::Blind), 0.0);
  EXPECT_FALSE(magnitudeError(Family::Presence, 0.0));
  EXPECT_EQ(*magnitudeError(Family::Presence, 1.0),
            "must be 0 for the presence family (it has nothing to scale)");
  EXPECT_EQ(defaultMagnitude(Family::Presence), 0.0);
  EXPECT_FALSE(magnitudeError(Family::Drop, 0.0));
  EXPECT_FALSE(magnitudeError(Family::Drop, 1.0));
  EXPECT_TRUE(magnitudeError(Family::Drop, 1.5));
  EXPECT_TRUE(magnitudeError(Family::Drop, -0.1));
  EXPECT_TRUE(magnitudeError(Family::Drop, NAN));
  EXPECT_EQ(defaultMagnitude(Family::Drop), 1.0);
}

TEST(EmplacementFamily, DropMovesTheShareOfTheObjectsRoundedHalfUp) {
  EXPECT_EQ(droppedCount(0.0, 7), 0);
  EXPECT_EQ(droppedCount(0.5, 7), 4);  // 3.5
  EXPECT_EQ(droppedCount(0.25, 4), 1);
  EXPECT_EQ(droppedCount(0.1, 4), 0);  // 0.4
  EXPECT_EQ(droppedCount(1.0, 7), 7);
}

}  // namespace
}  // namespace asr::evaluation
