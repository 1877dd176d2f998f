#include "sim/io/yaml/yaml_fields.h"

#include <gtest/gtest.h>

#include <string>

#include "core/geometry/stereo_frustum.h"
#include "sim/io/yaml/yaml_document.h"

namespace asr::sim {
namespace {

struct Inner {
  double a = 1;
};

struct Sample {
  double length = 0.5;
  double angle = 0.25;  // rad
  int count = 3;
  bool flag = true;
  StereoMode mode = StereoMode::Both;
  Eigen::Vector3d point = Eigen::Vector3d(1, 2, 3);
  Inner inner;
};

const FieldTable<Inner> kInner = {numberField("a", &Inner::a)};

const FieldTable<Sample> kSample = {numberField("length", &Sample::length, NumberRange::positive()),
                                    degreesField("angle", &Sample::angle),
                                    integerField("count", &Sample::count),
                                    booleanField("flag", &Sample::flag),
                                    enumField("mode", &Sample::mode, &parseStereoMode, &toString),
                                    vector3Field("point", &Sample::point),
                                    mappingField("inner", &Sample::inner, kInner, true)};

// `text` read through the table, and the diagnostics of reading it ("" when none).
std::pair<Sample, std::string> readSample(const std::string& text) {
  DiagnosticSink sink("s.yaml");
  Sample s;
  if (const auto doc = parseYamlDocument(text, {"a sample", "a mapping"}, sink)) {
    YamlReader reader(sink);
    MapReader m(reader, YamlField{*doc, "", doc->Mark()}, fieldKeys(kSample));
    readFields(m, kSample, s);
  }
  try {
    sink.throwIfAny();
  } catch (const ScenarioError& e) {
    return {s, e.what()};
  }
  return {s, ""};
}

TEST(YamlFields, TheWriterWritesWhatTheReaderReadsBack) {
  Sample s;
  s.length = 2.5;
  s.angle = 1.0;
  s.count = -4;
  s.flag = false;
  s.mode = StereoMode::Left;
  s.point = Eigen::Vector3d(-1, 0.125, 7);
  s.inner.a = 9;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  writeFields(out, kSample, s);
  out << YAML::EndMap;
  const std::string text = out.c_str();
  EXPECT_EQ(text.rfind("length: 2.5\nangle: 57.29577951308232", 0), 0u) << text;
  const auto [back, error] = readSample(text);
  EXPECT_EQ(error, "");
  EXPECT_EQ(back.length, 2.5);
  EXPECT_NEAR(back.angle, 1.0, 1e-15);
  EXPECT_EQ(back.count, -4);
  EXPECT_FALSE(back.flag);
  EXPECT_EQ(back.mode, StereoMode::Left);
  EXPECT_EQ(back.point, s.point);
  EXPECT_EQ(back.inner.a, 9);
}

TEST(YamlFields, MissingKeysKeepTheirValueAndBadOnesAreReportedAtTheirKeys) {
  const auto [s, error] = readSample("length: 0\nmode: stereo\ninner: {b: 1}\nlenght: 1\n");
  EXPECT_EQ(s.length, 0.5);
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(error,
            "s.yaml:1:9: length: must be > 0, got 0\n"
            "s.yaml:2:7: mode: unknown stereo mode \"stereo\": expected both, either, left or "
            "right\n"
            "s.yaml:3:9: inner.b: unknown key 'b' (expected one of: a)\n"
            "s.yaml:4:1: lenght: unknown key 'lenght'; did you mean 'length'?");
}

}  // namespace
}  // namespace asr::sim
