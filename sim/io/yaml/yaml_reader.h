#pragma once
// Typed readers for YAML values that report every problem (wrong type, wrong list length,
// non-finite or out-of-range number, unknown or missing key) to a DiagnosticSink instead of
// throwing, and return nothing for a bad value, so that one pass finds all independent errors.

#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "sim/io/yaml/yaml_diagnostics.h"

namespace asr::sim {

// A YAML value with where it came from.
struct YamlField {
  YAML::Node node;
  std::string path;  // key path, e.g. robot.camera.fovx
  YAML::Mark mark;   // the value's mark, or its key's when the value is empty (null)
};

// The allowed interval of a number: [lo, hi], each end open or closed, either end infinite.
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  static NumberRange any() { return {}; }
  static NumberRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static NumberRange nonNegative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  static NumberRange unitInterval() { return {0.0, 1.0}; }
  static NumberRange open(double lo, double hi) { return {lo, hi, true, true}; }
  static NumberRange closed(double lo, double hi) { return {lo, hi}; }
  static NumberRange leftOpen(double lo, double hi) { return {lo, hi, true, false}; }

  bool contains(double v) const;
  std::string describe() const;  // "> 0", ">= 0", "in [0, 1]", "in (0, 180)"
};

// A number for messages, with up to 6 significant digits.
std::string formatNumber(double v);

// "'abc'", "a list", "a mapping", "nothing": what a node is, for "expected X, got Y".
std::string describeNode(const YAML::Node& node);

class YamlReader {
 public:
  explicit YamlReader(DiagnosticSink& sink) : sink_(sink) {}

  DiagnosticSink& sink() { return sink_; }
  void error(const YamlField& field, const std::string& message);

  // A finite number (plain scalar, not quoted) in `range`.
  std::optional<double> number(const YamlField& field, const NumberRange& range = {});
  // An integer in [min, max]; `what` names the expectation ("a positive integer").
  std::optional<long long> integer(const YamlField& field, long long min, long long max,
                                   const std::string& what = "an integer");
  std::optional<unsigned long long> unsignedInteger(const YamlField& field);
  std::optional<bool> boolean(const YamlField& field);
  // Any non-empty scalar as text (so `id: 1` gives "1").
  std::optional<std::string> string(const YamlField& field);
  // The items of a sequence, each with its key path `path[i]`.
  std::optional<std::vector<YamlField>> list(const YamlField& field);
  // A list of numbers whose length is one of `sizes`, each finite and in `range`.
  std::optional<Eigen::VectorXd> numbers(const YamlField& field, std::initializer_list<int> sizes,
                                         const NumberRange& range = {});

 private:
  DiagnosticSink& sink_;
};

// A YAML mapping with a fixed set of allowed keys. Construction reports a non-mapping and every
// unknown key (with a did-you-mean); an invalid reader has no keys, so nothing cascades.
class MapReader {
 public:
  MapReader(YamlReader& reader, const YamlField& field, std::vector<std::string> allowed_keys);

  bool valid() const { return valid_; }
  const YamlField& field() const { return field_; }
  YamlReader& reader() { return reader_; }

  bool has(const std::string& key) const { return entries_.count(key) > 0; }
  std::optional<YamlField> get(const std::string& key) const;
  // Like get, but reports a missing key at the mapping's mark.
  std::optional<YamlField> require(const std::string& key);

  // Optional keys with a default: a missing key gives `fallback`, a bad value is reported
  // and gives `fallback` too.
  double number(const std::string& key, double fallback, const NumberRange& range = {});
  // An angle (or angular rate) given in degrees, `range` in degrees; returns radians.
  double degrees(const std::string& key, double fallback_rad, const NumberRange& range = {});
  int integer(const std::string& key, int fallback, int min, const std::string& what);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);

  // Required keys: nothing when missing (reported) or bad (reported).
  std::optional<double> requiredNumber(const std::string& key, const NumberRange& range = {});
  std::optional<std::string> requiredString(const std::string& key);

 private:
  YamlReader& reader_;
  YamlField field_;
  bool valid_ = false;
  std::map<std::string, YamlField> entries_;
};

}  // namespace asr::sim
