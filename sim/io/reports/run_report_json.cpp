#include "sim/io/reports/run_report_json.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/geometry/angles.h"
#include "core/scenario/detection_profile.h"

namespace asr::sim {
namespace {

using nlohmann::json;

// Names only here, at the output: the report holds the catalogue's ids.
json detectionJson(const Detection& d, const IdentityCatalogue& catalogue) {
  const Eigen::Vector3d p = d.X_WO.translation();
  const Eigen::Quaterniond q = orientationOf(d.X_WO);
  return {{"type", catalogue.typeName(catalogue.typeOf(d.object))},
          {"id", catalogue.instanceName(d.object)},
          {"position", {p.x(), p.y(), p.z()}},
          {"orientation", {q.w(), q.x(), q.y(), q.z()}}};
}

json configurationJson(const RobotConfiguration& c) {
  return {{"x", c.x},
          {"y", c.y},
          {"heading_deg", radToDeg(c.heading)},
          {"pan_deg", radToDeg(c.pan)},
          {"tilt_deg", radToDeg(c.tilt)}};
}

}  // namespace

std::string runReportJson(const RunReport& r, const RunInfo& info) {
  if (!r.catalogue) throw std::invalid_argument("runReportJson: the report has no catalogue");
  const IdentityCatalogue& catalogue = *r.catalogue;
  json j;
  j["scenario"] = info.scenario;
  j["constellation"] = info.constellation;
  j["strategy"] = info.strategy;
  j["oracle"] = info.oracle;
  j["seed"] = info.seed;
  j["detection"] = {{"profile", toString(info.detection.profile)},
                    {"keys_off_profile", keysOffProfile(info.detection)}};
  j["outcome"] = outcomeName(r.outcome);
  j["views"] = r.views.size();
  json found = json::array();
  for (const auto& d : r.found) found.push_back(detectionJson(d, catalogue));
  j["found"] = found;
  json scenes = json::array();
  json asked = json::array();
  for (const auto& s : r.scenes) {
    json scene{{"name", s.name},
               {"confidence", s.confidence},
               {"complete", s.complete},
               {"asked", s.asked}};
    if (s.presence) scene["presence"] = *s.presence;
    if (s.verdict) scene["verdict"] = toString(*s.verdict);
    scenes.push_back(std::move(scene));
    if (s.asked) asked.push_back(s.name);
  }
  j["scenes"] = scenes;
  // The question and whether the run answered it (docs/asr-loop.md, "Questions and answers").
  j["question"] = {{"scenes", asked},
                   {"answered", r.outcome == RunOutcome::QuestionAnswered ||
                                    r.outcome == RunOutcome::AllScenesRecognized}};
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["distance_m"] = r.distance_m;
  if (r.surfaces_seen) j["surfaces_seen"] = *r.surfaces_seen;
  json states = json::object();
  for (const auto& [name, s] : r.states)
    states[name] = {{"count", s.count},
                    {"avg_wall_s", s.count ? s.total_wall_s / s.count : 0.0},
                    {"avg_sim_s", s.count ? s.total_sim_s / s.count : 0.0}};
  j["states"] = states;
  const PictureTiming& p = info.pictures;
  j["pictures"] = {{"observers_wall_s", r.observer_wall_s},
                   {"steps", p.steps},
                   {"setup_s", p.setup_s},
                   {"render_s", p.render_s},
                   {"encode_s", p.encode_s},
                   {"wait_s", p.wait_s}};
  j["transitions"] = r.transitions.size();
  json views = json::array();
  for (const auto& v : r.views) {
    json detected = json::array();
    for (const auto& d : v.detections) detected.push_back(detectionJson(d, catalogue));
    views.push_back({{"goal", configurationJson(v.goal)},
                     {"reached", configurationJson(v.reached)},
                     {"searched_types", typeNames(catalogue, v.searched_types)},
                     {"detected", detected},
                     {"sim_time_s", v.sim_time_s}});
  }
  j["view_log"] = views;
  if (r.score)
    j["score"] = {{"objects_total", r.score->objects_total},
                  {"objects_found", r.score->objects_found},
                  {"objects_misplaced", r.score->objects_misplaced},
                  {"objects_false", r.score->objects_false},
                  {"scenes_complete", r.score->scenes_complete}};
  return j.dump(2) + "\n";
}

std::string transitionLogJsonl(const RunReport& r) {
  std::string out;
  for (std::size_t i = 0; i < r.transitions.size(); ++i) {
    const TransitionRecord& t = r.transitions[i];
    const json j = {{"index", i},
                    {"state", t.state},
                    {"machine", t.machine},
                    {"outcome", t.outcome},
                    {"next", t.next},
                    {"sim_time_s", t.sim_time_s},
                    {"wall_time_s", t.wall_time_s},
                    {"sim_duration_s", t.sim_duration_s},
                    {"wall_duration_s", t.wall_duration_s},
                    {"detail", t.detail}};
    out += j.dump() + "\n";
  }
  return out;
}

}  // namespace asr::sim
