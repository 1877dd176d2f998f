#pragma once
// The emplacement families of `asr evaluate` (docs/evaluation.md, "Families"): seeded ways of
// varying one constellation, each with a magnitude. The magnitude on the command line is a scale
// factor on the family's default amplitudes; FamilyAmplitude holds what a factor means.

#include <optional>
#include <string>

namespace asr::evaluation {

enum class Family {
  Start,   // the same objects; only the robot's start is drawn
  Shift,   // every object shifted and turned about the vertical, independently
  Group,   // the objects on each support surface moved together
  Rotate,  // one group of objects turned about its centre (the paper's constellation 5)
  Drop,    // a share of the objects dropped with physics onto any furniture top (sim/evaluation)
  Blind,   // the same objects; the start a random free pose, nothing need be in view
  // Each scene present or absent at random, its objects from a constellation that holds it
  // (core/evaluation/presence_draw.h); absent scenes' objects removed
  Presence,
};

// "start" | "shift" | "group" | "rotate" | "drop" | "blind" | "presence" (stable: used in files).
const char* toString(Family family);
// Inverse of toString; nothing for any other name.
std::optional<Family> parseFamily(const std::string& name);

// What a family does at one magnitude: shifts up to `shift_m` (m, a uniform point of the disc of
// that radius), turns by an angle of magnitude in [turn_min_rad, turn_max_rad] with a random sign.
struct FamilyAmplitude {
  double shift_m = 0.0;
  double turn_min_rad = 0.0;
  double turn_max_rad = 0.0;
};

// The amplitudes at magnitude 1: shift 4 cm / 10 deg, group 15 cm / 25 deg, rotate 10-20 deg;
// none for start, blind, presence and drop (whose magnitude is the share of objects dropped, not
// a scale).
FamilyAmplitude defaultAmplitude(Family family);
// The amplitudes at `factor` times the defaults.
FamilyAmplitude amplitudeAt(Family family, double factor);

// The accepted magnitudes: factors in [0, kMaxMagnitude] for shift, group and rotate (at 4 a
// group of objects turns by up to 100 deg, beyond which "a variant of the constellation" means
// little); a share in [0, 1] for drop; exactly 0 for start, blind and presence, which have
// nothing to scale.
constexpr double kMaxMagnitude = 4.0;
// Why `factor` is not a magnitude of `family`, or nothing when it is.
std::optional<std::string> magnitudeError(Family family, double factor);
// The objects drop moves at `share` of `objects`: round(share * objects), halves up.
int droppedCount(double share, int objects);
// The magnitudes used when none are given: {0} for start, blind and presence, {1} otherwise.
double defaultMagnitude(Family family);

}  // namespace asr::evaluation
