#include "sim/io/yaml/parameter_yaml.h"

#include <limits>

#include "core/geometry/angles.h"

namespace asr::sim {
namespace {

constexpr int kAnyInt = std::numeric_limits<int>::min();

// The keys of an `nbv:` mapping, in the order the writer emits them.
const std::vector<std::string> kNbvKeys = {"sphere_samples",
                                           "spacing_rule",
                                           "start_spacing",
                                           "min_spacing",
                                           "box_radii",
                                           "hex_radius",
                                           "spacing_exponent",
                                           "stop_rule",
                                           "epsilon",
                                           "position_threshold",
                                           "max_iterations",
                                           "refine_other_set",
                                           "normal_angle_threshold",
                                           "update_angle_threshold",
                                           "line_reference",
                                           "use_side_utility",
                                           "use_proximity_utility",
                                           "use_orientation_utility",
                                           "omega_utility",
                                           "omega_pan",
                                           "omega_tilt",
                                           "omega_rotation",
                                           "omega_base",
                                           "omega_recognition",
                                           "sigma_base",
                                           "aggregation",
                                           "cost_terms",
                                           "object_set_search",
                                           "stereo_mode"};

template <typename E>
void enumKey(MapReader& m, const std::string& key, E (*parse)(const std::string&), E& value) {
  if (const auto f = m.get(key))
    if (const auto v = readEnum(m.reader(), *f, parse)) value = *v;
}

void vector3Key(MapReader& m, const std::string& key, Eigen::Vector3d& value) {
  if (const auto f = m.get(key))
    if (const auto v = m.reader().numbers(*f, {3})) value = *v;
}

YAML::Emitter& flowVector(YAML::Emitter& out, const Eigen::Vector3d& v) {
  return out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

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
  std::vector<std::string> allowed = kNbvKeys;
  if (keys == NbvKeys::Scenario) allowed.push_back("clearance");
  MapReader m(r, field, allowed);
  p.sphere_samples = m.integer("sphere_samples", p.sphere_samples, kAnyInt, "an integer");
  enumKey(m, "spacing_rule", &nbv::parseSpacingRule, p.spacing_rule);
  p.start_spacing = m.number("start_spacing", p.start_spacing);
  p.min_spacing = m.number("min_spacing", p.min_spacing);
  p.box_radii = m.number("box_radii", p.box_radii);
  p.hex_radius = m.number("hex_radius", p.hex_radius);
  p.spacing_exponent = m.number("spacing_exponent", p.spacing_exponent);
  enumKey(m, "stop_rule", &nbv::parseStopRule, p.stop_rule);
  p.epsilon = m.number("epsilon", p.epsilon);
  p.position_threshold = m.number("position_threshold", p.position_threshold);
  p.max_iterations = m.integer("max_iterations", p.max_iterations, kAnyInt, "an integer");
  p.refine_other_set = m.boolean("refine_other_set", p.refine_other_set);
  p.normal_angle_threshold = m.degrees("normal_angle_threshold", p.normal_angle_threshold);
  p.update_angle_threshold = m.degrees("update_angle_threshold", p.update_angle_threshold);
  enumKey(m, "line_reference", &nbv::parseLineReference, p.line_reference);
  p.use_side_utility = m.boolean("use_side_utility", p.use_side_utility);
  p.use_proximity_utility = m.boolean("use_proximity_utility", p.use_proximity_utility);
  p.use_orientation_utility = m.boolean("use_orientation_utility", p.use_orientation_utility);
  p.omega_utility = m.number("omega_utility", p.omega_utility);
  p.omega_pan = m.number("omega_pan", p.omega_pan);
  p.omega_tilt = m.number("omega_tilt", p.omega_tilt);
  p.omega_rotation = m.number("omega_rotation", p.omega_rotation);
  p.omega_base = m.number("omega_base", p.omega_base);
  p.omega_recognition = m.number("omega_recognition", p.omega_recognition);
  p.sigma_base = m.number("sigma_base", p.sigma_base);
  enumKey(m, "aggregation", &nbv::parseAggregation, p.aggregation);
  enumKey(m, "cost_terms", &nbv::parseCostTerms, p.cost_terms);
  enumKey(m, "object_set_search", &nbv::parseObjectSetSearch, p.object_set_search);
  enumKey(m, "stereo_mode", &parseStereoMode, p.stereo_mode);
  if (keys == NbvKeys::Scenario) p.clearance = m.number("clearance", p.clearance);
}

void writeNbvSettings(YAML::Emitter& out, const nbv::NbvSettings& p) {
  auto key = [&out](const char* k) -> YAML::Emitter& {
    return out << YAML::Key << k << YAML::Value;
  };
  out << YAML::BeginMap;
  key("sphere_samples") << p.sphere_samples;
  key("spacing_rule") << nbv::toString(p.spacing_rule);
  key("start_spacing") << p.start_spacing;
  key("min_spacing") << p.min_spacing;
  key("box_radii") << p.box_radii;
  key("hex_radius") << p.hex_radius;
  key("spacing_exponent") << p.spacing_exponent;
  key("stop_rule") << nbv::toString(p.stop_rule);
  key("epsilon") << p.epsilon;
  key("position_threshold") << p.position_threshold;
  key("max_iterations") << p.max_iterations;
  key("refine_other_set") << p.refine_other_set;
  key("normal_angle_threshold") << radToDeg(p.normal_angle_threshold);
  key("update_angle_threshold") << radToDeg(p.update_angle_threshold);
  key("line_reference") << nbv::toString(p.line_reference);
  key("use_side_utility") << p.use_side_utility;
  key("use_proximity_utility") << p.use_proximity_utility;
  key("use_orientation_utility") << p.use_orientation_utility;
  key("omega_utility") << p.omega_utility;
  key("omega_pan") << p.omega_pan;
  key("omega_tilt") << p.omega_tilt;
  key("omega_rotation") << p.omega_rotation;
  key("omega_base") << p.omega_base;
  key("omega_recognition") << p.omega_recognition;
  key("sigma_base") << p.sigma_base;
  key("aggregation") << nbv::toString(p.aggregation);
  key("cost_terms") << nbv::toString(p.cost_terms);
  key("object_set_search") << nbv::toString(p.object_set_search);
  key("stereo_mode") << toString(p.stereo_mode);
  out << YAML::EndMap;
}

void readNbvHardware(YamlReader& r, const YamlField& field, nbv::NbvParameters& p) {
  MapReader m(r, field, {"radius", "frustum", "ptu", "mount"});
  p.robot_radius = m.number("radius", p.robot_radius);
  if (const auto f = m.get("frustum")) {
    MapReader fr(r, *f, {"fovx", "fovy", "ncp", "fcp"});
    p.frustum.fovx = fr.degrees("fovx", p.frustum.fovx);
    p.frustum.fovy = fr.degrees("fovy", p.frustum.fovy);
    p.frustum.ncp = fr.number("ncp", p.frustum.ncp);
    p.frustum.fcp = fr.number("fcp", p.frustum.fcp);
  }
  if (const auto f = m.get("ptu")) {
    MapReader t(r, *f, {"pan_min", "pan_max", "tilt_min", "tilt_max", "pan_speed", "tilt_speed"});
    p.ptu.pan_min = t.degrees("pan_min", p.ptu.pan_min);
    p.ptu.pan_max = t.degrees("pan_max", p.ptu.pan_max);
    p.ptu.tilt_min = t.degrees("tilt_min", p.ptu.tilt_min);
    p.ptu.tilt_max = t.degrees("tilt_max", p.ptu.tilt_max);
    p.ptu.pan_speed = t.degrees("pan_speed", p.ptu.pan_speed);
    p.ptu.tilt_speed = t.degrees("tilt_speed", p.ptu.tilt_speed);
  }
  if (const auto f = m.get("mount")) {
    MapReader t(r, *f, {"ptu_position", "pivot_offset", "stereo_baseline"});
    vector3Key(t, "ptu_position", p.mount.ptu_position_R);
    vector3Key(t, "pivot_offset", p.mount.pivot_offset_T);
    p.mount.stereo_baseline = t.number("stereo_baseline", p.mount.stereo_baseline);
  }
}

void writeNbvHardware(YAML::Emitter& out, const nbv::NbvParameters& p) {
  out << YAML::BeginMap;
  out << YAML::Key << "radius" << YAML::Value << p.robot_radius;
  out << YAML::Key << "frustum" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "fovx" << YAML::Value << radToDeg(p.frustum.fovx) << YAML::Key << "fovy" << YAML::Value
      << radToDeg(p.frustum.fovy) << YAML::Key << "ncp" << YAML::Value << p.frustum.ncp << YAML::Key
      << "fcp" << YAML::Value << p.frustum.fcp << YAML::EndMap;
  out << YAML::Key << "ptu" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [k, v] : {std::pair{"pan_min", p.ptu.pan_min},
                             {"pan_max", p.ptu.pan_max},
                             {"tilt_min", p.ptu.tilt_min},
                             {"tilt_max", p.ptu.tilt_max},
                             {"pan_speed", p.ptu.pan_speed},
                             {"tilt_speed", p.ptu.tilt_speed}})
    out << YAML::Key << k << YAML::Value << radToDeg(v);
  out << YAML::EndMap;
  out << YAML::Key << "mount" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "ptu_position" << YAML::Value;
  flowVector(out, p.mount.ptu_position_R);
  out << YAML::Key << "pivot_offset" << YAML::Value;
  flowVector(out, p.mount.pivot_offset_T);
  out << YAML::Key << "stereo_baseline" << YAML::Value << p.mount.stereo_baseline << YAML::EndMap;
  out << YAML::EndMap;
}

}  // namespace asr::sim
