#include <tuple>

#include "core/geometry/angles.h"
#include "sim/io/scenario/scenario_sections.h"

namespace asr::sim::scenario_io {

const std::vector<RobotNumber> kRobotNumbers = {
    {"radius", &Robot::radius, false},
    {"wheel_base", &Robot::wheel_base, false},
    {"max_linear_speed", &Robot::max_linear_speed, false},
    {"max_angular_speed", &Robot::max_angular_speed, true},
    {"max_linear_accel", &Robot::max_linear_accel, false},
    {"max_angular_accel", &Robot::max_angular_accel, true}};

namespace {

// A [min, max] limit pair in degrees, returned in radians.
std::optional<std::pair<double, double>> readLimits(Context& ctx, const YamlField& field) {
  const auto v = ctx.reader.numbers(field, {2});
  if (!v) return std::nullopt;
  if ((*v)[0] > (*v)[1]) {
    ctx.reader.error(field, "min must be <= max, got [" + formatNumber((*v)[0]) + ", " +
                                formatNumber((*v)[1]) + "]");
    return std::nullopt;
  }
  return std::make_pair(degToRad((*v)[0]), degToRad((*v)[1]));
}

void readPtu(Context& ctx, const YamlField& field, PanTiltUnit& ptu) {
  MapReader m(ctx.reader, field, {"pan", "tilt", "pan_speed", "tilt_speed"});
  if (const auto pan = m.get("pan")) {
    if (const auto limits = readLimits(ctx, *pan)) std::tie(ptu.pan_min, ptu.pan_max) = *limits;
  }
  if (const auto tilt = m.get("tilt")) {
    if (const auto limits = readLimits(ctx, *tilt)) std::tie(ptu.tilt_min, ptu.tilt_max) = *limits;
  }
  ptu.pan_speed = m.degrees("pan_speed", ptu.pan_speed, NumberRange::positive());
  ptu.tilt_speed = m.degrees("tilt_speed", ptu.tilt_speed, NumberRange::positive());
}

void readCamera(Context& ctx, const YamlField& field, Robot& robot) {
  MapReader m(ctx.reader, field,
              {"ptu_position", "pivot_offset", "stereo_baseline", "fovx", "fovy", "ncp", "fcp"});
  if (const auto f = m.get("ptu_position")) {
    if (const auto v = ctx.reader.numbers(*f, {3})) robot.mount.ptu_position_R = *v;
  }
  if (const auto f = m.get("pivot_offset")) {
    if (const auto v = ctx.reader.numbers(*f, {3})) robot.mount.pivot_offset_T = *v;
  }
  robot.mount.stereo_baseline =
      m.number("stereo_baseline", robot.mount.stereo_baseline, NumberRange::nonNegative());
  const NumberRange fov = NumberRange::open(0.0, 180.0);
  robot.frustum.fovx = m.degrees("fovx", robot.frustum.fovx, fov);
  robot.frustum.fovy = m.degrees("fovy", robot.frustum.fovy, fov);
  const auto ncp_field = m.get("ncp");
  const auto fcp_field = m.get("fcp");
  std::optional<double> ncp = robot.frustum.ncp, fcp = robot.frustum.fcp;
  if (ncp_field) ncp = ctx.reader.number(*ncp_field, NumberRange::positive());
  if (fcp_field) fcp = ctx.reader.number(*fcp_field, NumberRange::positive());
  if (!ncp || !fcp) return;
  if (*ncp >= *fcp) {  // the defaults are ordered, so at least one of the two was given
    const YamlField& at = fcp_field ? *fcp_field : *ncp_field;
    ctx.reader.error(
        at, "ncp must be < fcp, got ncp " + formatNumber(*ncp) + " >= fcp " + formatNumber(*fcp));
    return;
  }
  robot.frustum.ncp = *ncp;
  robot.frustum.fcp = *fcp;
}

}  // namespace

Robot readRobot(Context& ctx, const YamlField& field) {
  Robot robot;
  std::vector<std::string> keys;
  for (const RobotNumber& n : kRobotNumbers) keys.push_back(n.key);
  keys.insert(keys.end(), {"ptu", "camera"});
  MapReader m(ctx.reader, field, keys);
  const NumberRange positive = NumberRange::positive();
  for (const RobotNumber& n : kRobotNumbers)
    robot.*n.member = n.degrees ? m.degrees(n.key, robot.*n.member, positive)
                                : m.number(n.key, robot.*n.member, positive);
  if (const auto ptu = m.get("ptu")) {
    const std::size_t errors_before = ctx.reader.sink().size();
    readPtu(ctx, *ptu, robot.ptu);
    ctx.ptu_valid = ctx.reader.sink().size() == errors_before;
  }
  if (const auto camera = m.get("camera")) readCamera(ctx, *camera, robot);
  return robot;
}

}  // namespace asr::sim::scenario_io
