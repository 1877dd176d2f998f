#pragma once
// validate() of every parameter struct reports all bad fields at once, each under the key it has
// in the input file (e.g. "omega_utility", "navigation.grid_resolution"), so that the scenario
// loader can point at FILE:LINE:COLUMN: KEY.PATH and the NBV-problem loader at its own keys
// (docs/scenario-format.md, "Error messages"). Messages use the file's units: angles in degrees.

#include <string>
#include <vector>

namespace asr {

struct ParameterError {
  std::string key;      // the field's YAML key, relative to its section; dotted for nesting
  std::string message;  // "must be > 0", "must be in [0, 1]", ...
};
using ParameterErrors = std::vector<ParameterError>;

// Collects the errors of one validate(): each check adds one error when the value fails.
class ParameterCheck {
 public:
  void positive(const char* key, double v);      // finite, > 0
  void nonNegative(const char* key, double v);   // finite, >= 0
  void unitInterval(const char* key, double v);  // finite, in [0, 1]
  // Finite and in the interval, ends open or closed; the message shows it as "(lo, hi]".
  void inRange(const char* key, double v, double lo, double hi, bool lo_open, bool hi_open);
  // An angle (rad) in an interval given in degrees, reported in degrees.
  void degreesInRange(const char* key, double rad, double lo_deg, double hi_deg, bool lo_open,
                      bool hi_open);
  void positiveCount(const char* key, long long v);  // >= 1: "must be a positive integer"
  // Resource bounds (docs/scenario-format.md, "Resource bounds"): a value past them would take
  // more memory or time than a run on a 24 GiB, 2-core machine can give. `why` ends the message.
  void atMost(const char* key, double v, double hi, const char* why);
  void atLeast(const char* key, double v, double lo, const char* why);
  void fail(const std::string& key, const std::string& message);

  ParameterErrors errors() && { return std::move(errors_); }

 private:
  ParameterErrors errors_;
};

// The errors prefixed with `prefix` (a section key): "robot.radius" from "robot" and "radius".
ParameterErrors prefixed(const std::string& prefix, ParameterErrors errors);

// "key: message; key: message" for an exception's text.
std::string describe(const ParameterErrors& errors);

// Throws std::invalid_argument("invalid <what> parameters: <describe(errors)>") if any.
void throwIfInvalid(const ParameterErrors& errors, const std::string& what);

}  // namespace asr
