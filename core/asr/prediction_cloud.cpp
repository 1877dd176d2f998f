#include "core/asr/prediction_cloud.h"

#include <set>
#include <stdexcept>
#include <utility>

namespace asr {

nbv::PredictedPoses makePredictionCloud(const std::vector<ism::PredictedPose>& predictions,
                                        const ism::SceneModelSet& models,
                                        const Scenario& scenario,
                                        const std::vector<Detection>& found) {
  std::set<std::pair<std::string, std::string>> found_keys;
  for (const auto& d : found) found_keys.insert({d.type, d.id});
  nbv::PredictedPoses cloud;
  for (const auto& p : predictions) {
    const std::string& type = models.type_names.at(p.type);
    const std::string& id = models.instance_ids.at(p.instance);
    if (found_keys.count({type, id})) continue;
    int index = cloud.typeIndex(type);
    if (index < 0) {
      const ObjectType* t = scenario.findType(type);
      if (t == nullptr)
        throw std::invalid_argument("scene models use object type '" + type +
                                    "', which the scenario does not declare");
      index = cloud.addType({t->name, t->lines_of_sight, t->detection_runtime_s});
    }
    // The NBV rates points: the centre of the type's bounding box, which sits on the object
    // frame's z axis at half the height (objects have their origin at the bottom centre,
    // docs/assets.md), so that views are centred on the whole object and not on its foot.
    const double half_height = scenario.findType(type)->size.z() / 2;
    cloud.addPose(index, id, p.X_WO * Eigen::Translation3d(0, 0, half_height));
  }
  return cloud;
}

std::vector<std::string> dropExhaustedObjects(nbv::PredictedPoses& cloud, double ratio) {
  std::set<std::pair<std::string, std::string>> exhausted;
  std::vector<std::string> removed;
  for (const auto& o : cloud.lineCounts().objects) {
    if (o.total == 0 || o.total - o.active < ratio * o.total) continue;
    exhausted.insert({o.type, o.instance_id});
    removed.push_back(o.type + "/" + o.instance_id);
  }
  if (exhausted.empty()) return removed;
  nbv::PredictedPoses kept;
  for (const auto& t : cloud.types()) kept.addType(t);
  for (const auto& p : cloud.poses()) {
    if (exhausted.count({cloud.types()[p.type].name, p.instance_id})) continue;
    const std::size_t i = kept.addPose(p.type, p.instance_id, p.X_WB);
    for (std::size_t l = 0; l < p.active.size(); ++l)
      if (!p.active[l]) kept.setActive(i, l, false);
  }
  cloud = std::move(kept);
  return removed;
}

}  // namespace asr
