#include "core/evaluation/emplacement_family.h"

#include <cmath>

#include "core/geometry/angles.h"

namespace asr::evaluation {
namespace {

// The families whose only magnitude is 0: they move no object by an amount.
bool unscaled(Family family) {
  return family == Family::Start || family == Family::Blind || family == Family::Presence;
}

}  // namespace

const char* toString(Family family) {
  switch (family) {
    case Family::Start:
      return "start";
    case Family::Shift:
      return "shift";
    case Family::Group:
      return "group";
    case Family::Rotate:
      return "rotate";
    case Family::Drop:
      return "drop";
    case Family::Blind:
      return "blind";
    case Family::Presence:
      return "presence";
  }
  return "start";  // unreachable for valid enumerators
}

std::optional<Family> parseFamily(const std::string& name) {
  for (Family f : {Family::Start, Family::Shift, Family::Group, Family::Rotate, Family::Drop,
                   Family::Blind, Family::Presence})
    if (name == toString(f)) return f;
  return std::nullopt;
}

FamilyAmplitude defaultAmplitude(Family family) {
  switch (family) {
    case Family::Start:
    case Family::Drop:
    case Family::Blind:
    case Family::Presence:
      return {};
    case Family::Shift:
      return {0.04, 0.0, degToRad(10.0)};
    case Family::Group:
      return {0.15, 0.0, degToRad(25.0)};
    case Family::Rotate:
      return {0.0, degToRad(10.0), degToRad(20.0)};
  }
  return {};
}

FamilyAmplitude amplitudeAt(Family family, double factor) {
  const FamilyAmplitude a = defaultAmplitude(family);
  return {a.shift_m * factor, a.turn_min_rad * factor, a.turn_max_rad * factor};
}

std::optional<std::string> magnitudeError(Family family, double factor) {
  if (!std::isfinite(factor)) return "must be a finite number";
  if (unscaled(family)) {
    if (factor != 0.0)
      return std::string("must be 0 for the ") + toString(family) +
             " family (it has nothing to scale)";
    return std::nullopt;
  }
  if (family == Family::Drop) {
    if (factor < 0.0 || factor > 1.0) return "must be within [0, 1] (the share of objects dropped)";
    return std::nullopt;
  }
  if (factor < 0.0 || factor > kMaxMagnitude) return "must be within [0, 4] (a scale factor)";
  return std::nullopt;
}

int droppedCount(double share, int objects) {
  return static_cast<int>(std::floor(share * objects + 0.5));
}

double defaultMagnitude(Family family) { return unscaled(family) ? 0.0 : 1.0; }

}  // namespace asr::evaluation
