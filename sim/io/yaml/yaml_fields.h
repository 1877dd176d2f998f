#pragma once
// The keys of a struct's YAML mapping written once: a table of (key, member, form) from which
// the reader takes its allowed keys (for the unknown-key and did-you-mean messages) and reads
// each value, and the writer, where there is one, writes each value. The readers check only the
// form of a value (a number, an integer, a known name) and convert degrees to radians; whether
// the values are valid is the struct's validate() (parameter_yaml.h, reportParameterErrors).
//
//   const FieldTable<LaserParams> kLaser = {numberField("height", &LaserParams::height_m),
//                                           degreesField("fov", &LaserParams::fov_rad), ...};
//   MapReader m(reader, field, fieldKeys(kLaser));
//   readFields(m, kLaser, params);

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "core/geometry/angles.h"
#include "sim/io/yaml/yaml_reader.h"

namespace asr::sim {

// One key of the mapping of struct S. `read` reads the key from the mapping into the struct
// (a missing key leaves the member as it is, a bad value is reported and leaves it too);
// `write`, when the field is written, emits its value (the key is emitted by writeFields).
template <typename S>
struct FieldOf {
  std::string key;
  std::function<void(MapReader&, const std::string& key, S&)> read;
  std::function<void(YAML::Emitter&, const S&)> write;
};

template <typename S>
using FieldTable = std::vector<FieldOf<S>>;

// The keys of `table` in its order, then `extra` (keys the caller reads itself).
template <typename S>
std::vector<std::string> fieldKeys(const FieldTable<S>& table,
                                   std::vector<std::string> extra = {}) {
  std::vector<std::string> keys;
  for (const FieldOf<S>& f : table) keys.push_back(f.key);
  keys.insert(keys.end(), extra.begin(), extra.end());
  return keys;
}

template <typename S>
void readFields(MapReader& map, const FieldTable<S>& table, S& s) {
  for (const FieldOf<S>& f : table) f.read(map, f.key, s);
}

// Key and value of every written field, in table order, into a mapping the caller has begun.
template <typename S>
void writeFields(YAML::Emitter& out, const FieldTable<S>& table, const S& s) {
  for (const FieldOf<S>& f : table)
    if (f.write) {
      out << YAML::Key << f.key << YAML::Value;
      f.write(out, s);
    }
}

// `name` as an enum through `parse` (which throws std::invalid_argument with the accepted names);
// a bad name is reported at the field and gives nothing.
template <typename E>
std::optional<E> readEnum(YamlReader& reader, const YamlField& field,
                          E (*parse)(const std::string&)) {
  const auto name = reader.string(field);
  if (!name) return std::nullopt;
  try {
    return parse(*name);
  } catch (const std::invalid_argument& e) {
    reader.error(field, e.what());
    return std::nullopt;
  }
}

// A finite number in `range`, written as it is.
template <typename S>
FieldOf<S> numberField(std::string key, double S::*member, NumberRange range = {}) {
  return {std::move(key),
          [member, range](MapReader& m, const std::string& k, S& s) {
            s.*member = m.number(k, s.*member, range);
          },
          [member](YAML::Emitter& out, const S& s) { out << s.*member; }};
}

// An angle (or angular rate) in degrees in the file, `range` in degrees; radians in the struct.
template <typename S>
FieldOf<S> degreesField(std::string key, double S::*member, NumberRange range = {}) {
  return {std::move(key),
          [member, range](MapReader& m, const std::string& k, S& s) {
            s.*member = m.degrees(k, s.*member, range);
          },
          [member](YAML::Emitter& out, const S& s) { out << radToDeg(s.*member); }};
}

// Any integer (its range is the struct's validate()).
template <typename S>
FieldOf<S> integerField(std::string key, int S::*member) {
  return {std::move(key),
          [member](MapReader& m, const std::string& k, S& s) {
            s.*member = m.integer(k, s.*member, std::numeric_limits<int>::min(), "an integer");
          },
          [member](YAML::Emitter& out, const S& s) { out << s.*member; }};
}

template <typename S>
FieldOf<S> booleanField(std::string key, bool S::*member) {
  return {
      std::move(key),
      [member](MapReader& m, const std::string& k, S& s) { s.*member = m.boolean(k, s.*member); },
      [member](YAML::Emitter& out, const S& s) { out << s.*member; }};
}

// [x, y, z], written as a flow list.
template <typename S>
FieldOf<S> vector3Field(std::string key, Eigen::Vector3d S::*member) {
  return {std::move(key),
          [member](MapReader& m, const std::string& k, S& s) {
            if (const auto f = m.get(k))
              if (const auto v = m.reader().numbers(*f, {3})) s.*member = *v;
          },
          [member](YAML::Emitter& out, const S& s) {
            const Eigen::Vector3d& v = s.*member;
            out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
          }};
}

// An enum by name through `parse` (which throws std::invalid_argument with the accepted names,
// readEnum), written as `name(value)`.
template <typename S, typename E>
FieldOf<S> enumField(std::string key, E S::*member, E (*parse)(const std::string&),
                     const char* (*name)(E)) {
  return {std::move(key),
          [member, parse](MapReader& m, const std::string& k, S& s) {
            if (const auto f = m.get(k))
              if (const auto v = readEnum(m.reader(), *f, parse)) s.*member = *v;
          },
          [member, name](YAML::Emitter& out, const S& s) { out << name(s.*member); }};
}

// An enum by one of `names` (an unknown one is reported as "unknown <what> 'x'" with a
// did-you-mean and the choices), parsed by `parse`; read only.
template <typename S, typename E>
FieldOf<S> choiceField(std::string key, E S::*member, std::string what,
                       std::vector<std::string> names, E (*parse)(const std::string&)) {
  return {std::move(key),
          [member, what = std::move(what), names = std::move(names), parse](
              MapReader& m, const std::string& k, S& s) {
            const auto f = m.get(k);
            if (!f) return;
            const auto text = m.reader().string(*f);
            if (!text) return;
            bool known = false;
            for (const std::string& n : names) known = known || n == *text;
            if (known)
              s.*member = parse(*text);
            else
              m.reader().error(
                  *f, "unknown " + what + " '" + *text + "'" + didYouMean(*text, names, true));
          },
          nullptr};
}

// A nested mapping read and written by `table` (a missing key leaves the member as it is);
// written in flow style when `flow`.
template <typename S, typename Sub>
FieldOf<S> mappingField(std::string key, Sub S::*member, const FieldTable<Sub>& table,
                        bool flow = false) {
  return {std::move(key),
          [member, &table](MapReader& m, const std::string& k, S& s) {
            if (const auto f = m.get(k)) {
              MapReader sub(m.reader(), *f, fieldKeys(table));
              readFields(sub, table, s.*member);
            }
          },
          [member, &table, flow](YAML::Emitter& out, const S& s) {
            if (flow) out << YAML::Flow;
            out << YAML::BeginMap;
            writeFields(out, table, s.*member);
            out << YAML::EndMap;
          }};
}

}  // namespace asr::sim
