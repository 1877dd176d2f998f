#include "sim/io/nbv/nbv_result_json.h"

#include <nlohmann/json.hpp>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"

namespace asr::sim {

std::string nbvResultJson(const nbv::NbvProblem& pb, const nbv::NbvResult& r,
                          std::optional<NbvTiming> timing) {
  using nlohmann::json;
  json j;
  j["found"] = r.found;
  const auto& v = r.best;
  const Eigen::Vector3d p = v.X_WP.translation();
  const Eigen::Vector3d d = viewDirection(v.X_WP);
  const Eigen::Quaterniond q = orientationOf(v.X_WP);
  j["view"] = {{"position", {p.x(), p.y(), p.z()}},
               {"orientation", {q.w(), q.x(), q.y(), q.z()}},
               {"direction", {d.x(), d.y(), d.z()}}};
  json objects = json::array();
  for (int t : v.types) objects.push_back(pb.poses.types()[t].name);
  j["objects"] = objects;
  const auto& c = v.configuration;
  j["configuration"] = {{"x", c.x},
                        {"y", c.y},
                        {"heading_deg", radToDeg(c.heading)},
                        {"pan_deg", radToDeg(c.pan)},
                        {"tilt_deg", radToDeg(c.tilt)}};
  j["utility"] = v.utility;
  j["costs"] = {{"base_distance", v.costs.base_distance},
                {"base_rotation", v.costs.base_rotation},
                {"pan", v.costs.pan},
                {"tilt", v.costs.tilt},
                {"ptu", v.costs.ptu},
                {"ptu_axis", nbv::toString(v.costs.ptu_axis)},
                {"recognition", v.recognition}};
  j["reward"] = v.reward;
  j["candidates_rated"] = r.candidates_rated;
  json steps = json::array();
  for (const auto& s : r.steps) {
    json step = {{"contractor", s.contractor},
                 {"hex_radius", s.hex_radius},
                 {"positions", s.positions.size()},
                 {"candidates_rated", s.candidates_rated},
                 {"found", s.found}};
    if (s.found) {
      const Eigen::Vector3d sp = s.best.X_WP.translation();
      step["best_position"] = {sp.x(), sp.y(), sp.z()};
      step["best_reward"] = s.best.reward;
    }
    steps.push_back(step);
  }
  j["iterations"] = steps;
  if (timing) j["timing"] = {{"median_ms", timing->median_ms}, {"index_ms", timing->index_ms}};
  return j.dump(2);
}

}  // namespace asr::sim
