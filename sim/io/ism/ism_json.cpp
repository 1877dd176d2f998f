#include "sim/io/ism/ism_json.h"

#include <nlohmann/json.hpp>

namespace asr::sim {
namespace {

using nlohmann::ordered_json;

ordered_json poseJson(const Pose3& X) {
  const Eigen::Quaterniond q = orientationOf(X);
  const Eigen::Vector3d p = X.translation();
  return {{"position", {p.x(), p.y(), p.z()}}, {"orientation", {q.w(), q.x(), q.y(), q.z()}}};
}

ordered_json objectJson(const ism::SceneModelSet& m, int type, int instance) {
  return {{"type", m.type_names.at(type)}, {"id", m.instance_ids.at(instance)}};
}

ordered_json instanceJson(const ism::SceneModelSet& m, const ism::SceneInstance& s) {
  ordered_json matched = ordered_json::array(), missing = ordered_json::array();
  for (const auto& o : s.matched) {
    ordered_json e = objectJson(m, o.type, o.instance);
    e.update(poseJson(o.X_WO));
    matched.push_back(e);
  }
  for (const auto& k : s.missing) missing.push_back(objectJson(m, k.type, k.instance));
  return {{"scene", m.scenes.at(s.scene).scene_name},
          {"confidence", s.confidence},
          {"reference_pose", poseJson(s.X_WF)},
          {"matched", matched},
          {"missing", missing}};
}

}  // namespace

std::string recognitionJson(const ism::SceneModelSet& models,
                            const std::vector<ism::SceneInstance>& instances,
                            const std::optional<CallTiming>& timing) {
  ordered_json j;
  ordered_json list = ordered_json::array();
  for (const auto& s : instances) list.push_back(instanceJson(models, s));
  j["instances"] = list;
  if (timing) j["timing"] = {{"median_ms", timing->median_ms}, {"calls", timing->calls}};
  return j.dump(2) + "\n";
}

std::string predictionJson(const ism::SceneModelSet& models,
                           const std::vector<ism::ScenePrediction>& predictions) {
  ordered_json list = ordered_json::array();
  for (const auto& p : predictions) {
    ordered_json e = instanceJson(models, p.instance);
    e.erase("matched");
    ordered_json poses = ordered_json::array();
    for (const auto& pose : p.poses) {
      ordered_json o = objectJson(models, pose.type, pose.instance);
      o.update(poseJson(pose.X_WO));
      poses.push_back(o);
    }
    e["poses"] = poses;
    list.push_back(e);
  }
  ordered_json j;
  j["predictions"] = list;
  return j.dump(2) + "\n";
}

}  // namespace asr::sim
