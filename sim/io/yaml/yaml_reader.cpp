#include "sim/io/yaml/yaml_reader.h"

#include <cmath>
#include <sstream>

#include "core/geometry/angles.h"

namespace asr::sim {
namespace {

// Quoted scalars carry the non-specific tag "!": `"30"` is a string, not a number.
bool isPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

std::string sizesPhrase(std::initializer_list<int> sizes) {
  std::string s;
  std::size_t i = 0;
  for (int n : sizes) {
    if (i > 0) s += (i + 1 == sizes.size()) ? " or " : ", ";
    s += std::to_string(n);
    ++i;
  }
  return s;
}

}  // namespace

bool NumberRange::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string NumberRange::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + formatNumber(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + formatNumber(hi);
  return "any number";
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string describeNode(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return (node.Tag() == "!" ? "the string '" : "'") + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "nothing";
  }
}

void YamlReader::error(const YamlField& field, const std::string& message) {
  sink_.error(field.mark, field.path, message);
}

std::optional<double> YamlReader::number(const YamlField& field, const NumberRange& range) {
  double v = 0.0;
  if (!isPlainScalar(field.node) || !YAML::convert<double>::decode(field.node, v)) {
    error(field, "expected a number, got " + describeNode(field.node));
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    error(field, "must be a finite number, got " + field.node.Scalar());
    return std::nullopt;
  }
  if (!range.contains(v)) {
    error(field, "must be " + range.describe() + ", got " + field.node.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<long long> YamlReader::integer(const YamlField& field, long long min, long long max,
                                             const std::string& what) {
  long long v = 0;
  if (!isPlainScalar(field.node) || !YAML::convert<long long>::decode(field.node, v)) {
    error(field, "expected " + what + ", got " + describeNode(field.node));
    return std::nullopt;
  }
  if (v < min || v > max) {
    error(field, "must be " + what + ", got " + field.node.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<unsigned long long> YamlReader::unsignedInteger(const YamlField& field) {
  unsigned long long v = 0;
  if (!isPlainScalar(field.node) || !YAML::convert<unsigned long long>::decode(field.node, v)) {
    error(field, "expected a non-negative integer, got " + describeNode(field.node));
    return std::nullopt;
  }
  return v;
}

std::optional<bool> YamlReader::boolean(const YamlField& field) {
  bool v = false;
  if (!isPlainScalar(field.node) || !YAML::convert<bool>::decode(field.node, v)) {
    error(field, "expected true or false, got " + describeNode(field.node));
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> YamlReader::string(const YamlField& field) {
  if (!field.node.IsScalar()) {
    error(field, "expected a string, got " + describeNode(field.node));
    return std::nullopt;
  }
  if (field.node.Scalar().empty()) {
    error(field, "must not be empty");
    return std::nullopt;
  }
  return field.node.Scalar();
}

std::optional<std::vector<YamlField>> YamlReader::list(const YamlField& field) {
  if (!field.node.IsSequence()) {
    error(field, "expected a list, got " + describeNode(field.node));
    return std::nullopt;
  }
  std::vector<YamlField> items;
  for (std::size_t i = 0; i < field.node.size(); ++i) {
    const YAML::Node item = field.node[i];
    items.push_back(
        YamlField{item, indexKeyPath(field.path, i), item.IsNull() ? field.mark : item.Mark()});
  }
  return items;
}

std::optional<Eigen::VectorXd> YamlReader::numbers(const YamlField& field,
                                                   std::initializer_list<int> sizes,
                                                   const NumberRange& range) {
  const std::string expected = "expected a list of " + sizesPhrase(sizes) + " numbers";
  if (!field.node.IsSequence()) {
    error(field, expected + ", got " + describeNode(field.node));
    return std::nullopt;
  }
  const int n = static_cast<int>(field.node.size());
  bool size_ok = false;
  for (int s : sizes) size_ok = size_ok || s == n;
  if (!size_ok) {
    error(field, expected + ", got " + std::to_string(n) + (n == 1 ? " item" : " items"));
    return std::nullopt;
  }
  Eigen::VectorXd v(n);
  bool ok = true;
  const auto items = list(field);
  for (int i = 0; i < n; ++i) {
    const auto x = number((*items)[static_cast<std::size_t>(i)], range);
    ok = ok && x.has_value();
    v[i] = x.value_or(0.0);
  }
  if (!ok) return std::nullopt;
  return v;
}

MapReader::MapReader(YamlReader& reader, const YamlField& field,
                     std::vector<std::string> allowed_keys)
    : reader_(reader), field_(field) {
  if (!field.node.IsMap()) {
    reader_.error(field, "expected a mapping, got " + describeNode(field.node));
    return;
  }
  valid_ = true;
  for (auto it = field.node.begin(); it != field.node.end(); ++it) {
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;
    if (!key.IsScalar()) {
      reader_.sink().error(key.Mark(), field.path,
                           "keys must be plain names, got " + describeNode(key));
      continue;
    }
    const std::string name = key.Scalar();
    const std::string path = childKeyPath(field.path, name);
    bool known = false;
    for (const auto& k : allowed_keys) known = known || k == name;
    if (!known) {
      reader_.sink().error(key.Mark(), path,
                           "unknown key '" + name + "'" + didYouMean(name, allowed_keys, true));
      continue;
    }
    // A key given twice is reported by the document parse (yaml_document.h); keep the first.
    entries_.emplace(name, YamlField{value, path, value.IsNull() ? key.Mark() : value.Mark()});
  }
}

std::optional<YamlField> MapReader::get(const std::string& key) const {
  const auto it = entries_.find(key);
  if (it == entries_.end()) return std::nullopt;
  return it->second;
}

std::optional<YamlField> MapReader::require(const std::string& key) {
  auto f = get(key);
  if (!f && valid_)
    reader_.sink().error(field_.mark, childKeyPath(field_.path, key),
                         "missing required key '" + key + "'");
  return f;
}

double MapReader::number(const std::string& key, double fallback, const NumberRange& range) {
  const auto f = get(key);
  if (!f) return fallback;
  return reader_.number(*f, range).value_or(fallback);
}

double MapReader::degrees(const std::string& key, double fallback_rad, const NumberRange& range) {
  const auto f = get(key);
  if (!f) return fallback_rad;
  const auto deg = reader_.number(*f, range);
  return deg ? degToRad(*deg) : fallback_rad;
}

int MapReader::integer(const std::string& key, int fallback, int min, const std::string& what) {
  const auto f = get(key);
  if (!f) return fallback;
  const auto v = reader_.integer(*f, min, std::numeric_limits<int>::max(), what);
  return v ? static_cast<int>(*v) : fallback;
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  const auto f = get(key);
  if (!f) return fallback;
  return reader_.boolean(*f).value_or(fallback);
}

std::string MapReader::string(const std::string& key, const std::string& fallback) {
  const auto f = get(key);
  if (!f) return fallback;
  return reader_.string(*f).value_or(fallback);
}

std::optional<double> MapReader::requiredNumber(const std::string& key, const NumberRange& range) {
  const auto f = require(key);
  if (!f) return std::nullopt;
  return reader_.number(*f, range);
}

std::optional<std::string> MapReader::requiredString(const std::string& key) {
  const auto f = require(key);
  if (!f) return std::nullopt;
  return reader_.string(*f);
}

}  // namespace asr::sim
