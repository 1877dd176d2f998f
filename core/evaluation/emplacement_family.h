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
};

// "start" | "shift" | "group" | "rotate" (stable: used in files).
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

// The amplitudes at magnitude 1: shift 4 cm / 10 deg, group 15 cm / 25 deg, rotate 10-20 deg,
// start none.
FamilyAmplitude defaultAmplitude(Family family);
// The amplitudes at `factor` times the defaults.
FamilyAmplitude amplitudeAt(Family family, double factor);

// The accepted magnitude factors: [0, kMaxMagnitude] for the moving families (at 4 a group of
// objects turns by up to 100 deg, beyond which "a variant of the constellation" means little),
// exactly 0 for start, which has nothing to scale.
constexpr double kMaxMagnitude = 4.0;
// Why `factor` is not a magnitude of `family`, or nothing when it is.
std::optional<std::string> magnitudeError(Family family, double factor);
// The magnitudes used when none are given: {0} for start, {1} otherwise.
double defaultMagnitude(Family family);

}  // namespace asr::evaluation
