#include "core/common/parameter_check.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/geometry/angles.h"

namespace asr {
namespace {

// Written through a stream: GCC 12 reports a false -Wrestrict on chains of string + here.
std::string interval(double lo, double hi, bool lo_open, bool hi_open) {
  std::ostringstream s;
  s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  return s.str();
}

bool inside(double v, double lo, double hi, bool lo_open, bool hi_open) {
  return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

}  // namespace

void ParameterCheck::positive(const char* key, double v) {
  if (!(std::isfinite(v) && v > 0)) fail(key, "must be > 0");
}

void ParameterCheck::nonNegative(const char* key, double v) {
  if (!(std::isfinite(v) && v >= 0)) fail(key, "must be >= 0");
}

void ParameterCheck::unitInterval(const char* key, double v) {
  inRange(key, v, 0.0, 1.0, false, false);
}

void ParameterCheck::inRange(const char* key, double v, double lo, double hi, bool lo_open,
                             bool hi_open) {
  if (!inside(v, lo, hi, lo_open, hi_open))
    fail(key, "must be in " + interval(lo, hi, lo_open, hi_open));
}

void ParameterCheck::degreesInRange(const char* key, double rad, double lo_deg, double hi_deg,
                                    bool lo_open, bool hi_open) {
  // The bounds converted as the readers convert the file's degrees, so that a bound typed in the
  // file (180) passes.
  if (!inside(rad, degToRad(lo_deg), degToRad(hi_deg), lo_open, hi_open))
    fail(key, "must be in " + interval(lo_deg, hi_deg, lo_open, hi_open) + " degrees");
}

void ParameterCheck::positiveCount(const char* key, long long v) {
  if (v < 1) fail(key, "must be a positive integer");
}

void ParameterCheck::atMost(const char* key, double v, double hi, const char* why) {
  if (!(std::isfinite(v) && v > hi)) return;
  std::ostringstream message;
  message << "must be <= " << hi << " (" << why << ")";
  fail(key, message.str());
}

void ParameterCheck::atLeast(const char* key, double v, double lo, const char* why) {
  if (!(std::isfinite(v) && v > 0 && v < lo)) return;
  std::ostringstream message;
  message << "must be >= " << lo << " (" << why << ")";
  fail(key, message.str());
}

void ParameterCheck::fail(const std::string& key, const std::string& message) {
  errors_.push_back({key, message});
}

ParameterErrors prefixed(const std::string& prefix, ParameterErrors errors) {
  for (ParameterError& e : errors) e.key = prefix + "." + e.key;
  return errors;
}

std::string describe(const ParameterErrors& errors) {
  std::string text;
  for (const ParameterError& e : errors)
    text += (text.empty() ? "" : "; ") + e.key + ": " + e.message;
  return text;
}

void throwIfInvalid(const ParameterErrors& errors, const std::string& what) {
  if (!errors.empty())
    throw std::invalid_argument("invalid " + what + " parameters: " + describe(errors));
}

}  // namespace asr
