#include "sim/io/yaml/parameter_yaml.h"

#include <limits>

#include "core/geometry/angles.h"
#include "sim/io/yaml/yaml_fields.h"

namespace asr::sim {
namespace {

using nbv::NbvSettings;

// The keys of an `nbv:` mapping, in the order the writer emits them.
const FieldTable<NbvSettings> kNbvSettings = {
    integerField("sphere_samples", &NbvSettings::sphere_samples),
    enumField("spacing_rule", &NbvSettings::spacing_rule, &nbv::parseSpacingRule, &nbv::toString),
    numberField("start_spacing", &NbvSettings::start_spacing),
    numberField("min_spacing", &NbvSettings::min_spacing),
    enumField("box_rule", &NbvSettings::box_rule, &nbv::parseBoxRule, &nbv::toString),
    numberField("box_radii", &NbvSettings::box_radii),
    numberField("hex_radius", &NbvSettings::hex_radius),
    numberField("spacing_exponent", &NbvSettings::spacing_exponent),
    enumField("stop_rule", &NbvSettings::stop_rule, &nbv::parseStopRule, &nbv::toString),
    numberField("epsilon", &NbvSettings::epsilon),
    numberField("position_threshold", &NbvSettings::position_threshold),
    integerField("max_iterations", &NbvSettings::max_iterations),
    booleanField("refine_other_set", &NbvSettings::refine_other_set),
    degreesField("normal_angle_threshold", &NbvSettings::normal_angle_threshold),
    degreesField("update_angle_threshold", &NbvSettings::update_angle_threshold),
    enumField("line_reference", &NbvSettings::line_reference, &nbv::parseLineReference,
              &nbv::toString),
    booleanField("use_side_utility", &NbvSettings::use_side_utility),
    booleanField("use_proximity_utility", &NbvSettings::use_proximity_utility),
    booleanField("use_orientation_utility", &NbvSettings::use_orientation_utility),
    numberField("omega_utility", &NbvSettings::omega_utility),
    numberField("omega_pan", &NbvSettings::omega_pan),
    numberField("omega_tilt", &NbvSettings::omega_tilt),
    numberField("omega_rotation", &NbvSettings::omega_rotation),
    numberField("omega_base", &NbvSettings::omega_base),
    numberField("omega_recognition", &NbvSettings::omega_recognition),
    numberField("sigma_base", &NbvSettings::sigma_base),
    enumField("aggregation", &NbvSettings::aggregation, &nbv::parseAggregation, &nbv::toString),
    enumField("cost_terms", &NbvSettings::cost_terms, &nbv::parseCostTerms, &nbv::toString),
    enumField("object_set_search", &NbvSettings::object_set_search, &nbv::parseObjectSetSearch,
              &nbv::toString),
    enumField("stereo_mode", &NbvSettings::stereo_mode, &parseStereoMode, &toString)};

// A scenario's `nbv:` also holds the clearance (a problem file gives the inflated radius).
const FieldTable<NbvSettings> kScenarioOnly = {numberField("clearance", &NbvSettings::clearance)};

const FieldTable<FrustumParams> kFrustum = {
    degreesField("fovx", &FrustumParams::fovx), degreesField("fovy", &FrustumParams::fovy),
    numberField("ncp", &FrustumParams::ncp), numberField("fcp", &FrustumParams::fcp)};

const FieldTable<PanTiltUnit> kPtu = {degreesField("pan_min", &PanTiltUnit::pan_min),
                                      degreesField("pan_max", &PanTiltUnit::pan_max),
                                      degreesField("tilt_min", &PanTiltUnit::tilt_min),
                                      degreesField("tilt_max", &PanTiltUnit::tilt_max),
                                      degreesField("pan_speed", &PanTiltUnit::pan_speed),
                                      degreesField("tilt_speed", &PanTiltUnit::tilt_speed)};

const FieldTable<CameraMount> kMount = {
    vector3Field("ptu_position", &CameraMount::ptu_position_R),
    vector3Field("pivot_offset", &CameraMount::pivot_offset_T),
    numberField("stereo_baseline", &CameraMount::stereo_baseline)};

// The `robot:` mapping of a problem file.
const FieldTable<nbv::NbvParameters> kHardware = {
    numberField("radius", &nbv::NbvParameters::robot_radius),
    mappingField("frustum", &nbv::NbvParameters::frustum, kFrustum, true),
    mappingField("ptu", &nbv::NbvParameters::ptu, kPtu, true),
    mappingField("mount", &nbv::NbvParameters::mount, kMount)};

// The node at a dotted key below `node`, as far as the file has it; `complete` tells whether
// every part was there.
YAML::Node nodeAt(const YAML::Node& node, const std::string& key, bool& complete) {
  // reset(), not operator=: assigning to a yaml-cpp Node would rewrite the document.
  YAML::Node at;
  at.reset(node);
  complete = true;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t end = std::min(key.find('.', begin), key.size());
    const std::string part = key.substr(begin, end - begin);
    const YAML::Node& const_at = at;  // const lookup: never inserts
    if (!const_at.IsMap() || !const_at[part]) {
      complete = false;
      return at;
    }
    at.reset(const_at[part]);
    begin = end + 1;
  }
  return at;
}

}  // namespace

void reportParameterErrors(YamlReader& reader, const YamlField& section,
                           const ParameterErrors& errors) {
  for (const ParameterError& e : errors) {
    const std::string path = childKeyPath(section.path, e.key);
    if (reader.sink().reported(path)) continue;
    bool complete = false;
    const YAML::Node at = nodeAt(section.node, e.key, complete);
    std::string message = e.message;
    if (complete && at.IsScalar()) message += ", got " + at.Scalar();
    const YAML::Mark mark = at.Mark().is_null() || at.Mark().line < 0 ? section.mark : at.Mark();
    reader.sink().error(mark, path, message);
  }
}

void readNbvSettings(YamlReader& r, const YamlField& field, NbvKeys keys, nbv::NbvSettings& p) {
  const bool scenario = keys == NbvKeys::Scenario;
  MapReader m(
      r, field,
      fieldKeys(kNbvSettings, scenario ? fieldKeys(kScenarioOnly) : std::vector<std::string>{}));
  readFields(m, kNbvSettings, p);
  if (scenario) readFields(m, kScenarioOnly, p);
}

void writeNbvSettings(YAML::Emitter& out, const nbv::NbvSettings& p) {
  out << YAML::BeginMap;
  writeFields(out, kNbvSettings, p);
  out << YAML::EndMap;
}

void readNbvHardware(YamlReader& r, const YamlField& field, nbv::NbvParameters& p) {
  MapReader m(r, field, fieldKeys(kHardware));
  readFields(m, kHardware, p);
}

void writeNbvHardware(YAML::Emitter& out, const nbv::NbvParameters& p) {
  out << YAML::BeginMap;
  writeFields(out, kHardware, p);
  out << YAML::EndMap;
}

}  // namespace asr::sim
