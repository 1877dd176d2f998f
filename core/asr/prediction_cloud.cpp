#include "core/asr/prediction_cloud.h"

#include <map>
#include <set>
#include <utility>

namespace asr {
namespace {

int cloudIndexOf(const nbv::PredictedPoses& cloud, TypeId type) {
  for (std::size_t i = 0; i < cloud.types().size(); ++i)
    if (cloud.types()[i].id == type.value) return static_cast<int>(i);
  return -1;
}

}  // namespace

nbv::PredictedPoses makePredictionCloud(const std::vector<Prediction>& predictions,
                                        const IdentityCatalogue& catalogue,
                                        const std::vector<Detection>& found) {
  std::set<ObjectId> found_objects;
  for (const auto& d : found) found_objects.insert(d.object);
  nbv::PredictedPoses cloud;
  for (const auto& p : predictions) {
    const ObjectId object = p.object;
    if (found_objects.count(object)) continue;
    const TypeId type_id = catalogue.typeOf(object);
    const ObjectType& type = catalogue.type(type_id);
    int index = cloudIndexOf(cloud, type_id);
    if (index < 0)
      index =
          cloud.addType({type.name, type.lines_of_sight, type.detection_runtime_s, type_id.value});
    // The NBV rates points: the centre of the type's bounding box (for a `size` type on the
    // object frame's z axis at half the height, docs/assets.md; a `box` type's wherever its box
    // is), so that views are centred on the whole object and not on its origin.
    const Pose3 X_WB = p.X_WO * Eigen::Translation3d(type.boxO().center());
    cloud.addPose(index, catalogue.instanceName(object), X_WB, object.value);
  }
  return cloud;
}

std::vector<ObjectId> dropExhaustedObjects(nbv::PredictedPoses& cloud, double ratio) {
  struct Lines {
    int active = 0;
    int total = 0;
  };
  std::map<ObjectId, Lines> lines;  // by id: in name order, as the log lists them
  for (const auto& p : cloud.poses()) {
    Lines& l = lines[ObjectId{p.object}];
    l.active += p.activeCount();
    l.total += static_cast<int>(p.active.size());
  }
  std::set<ObjectId> exhausted;
  std::vector<ObjectId> removed;
  for (const auto& [object, l] : lines) {
    if (l.total == 0 || l.total - l.active < ratio * l.total) continue;
    exhausted.insert(object);
    removed.push_back(object);
  }
  if (exhausted.empty()) return removed;
  nbv::PredictedPoses kept;
  for (const auto& t : cloud.types()) kept.addType(t);
  for (const auto& p : cloud.poses()) {
    if (exhausted.count(ObjectId{p.object})) continue;
    const std::size_t i = kept.addPose(p.type, p.instance_id, p.X_WB, p.object);
    for (std::size_t l = 0; l < p.active.size(); ++l)
      if (!p.active[l]) kept.setActive(i, l, false);
  }
  cloud = std::move(kept);
  return removed;
}

TypeId typeIdOf(const nbv::PredictedPoses& cloud, int index) {
  return TypeId{cloud.types().at(index).id};
}

std::vector<TypeId> typeIdsOf(const nbv::PredictedPoses& cloud, const std::vector<int>& indices) {
  std::vector<TypeId> ids;
  for (const int i : indices) ids.push_back(typeIdOf(cloud, i));
  return ids;
}

std::vector<int> typeIndices(const nbv::PredictedPoses& cloud, const std::vector<TypeId>& types) {
  std::vector<int> indices;
  for (const TypeId t : types)
    if (const int i = cloudIndexOf(cloud, t); i >= 0) indices.push_back(i);
  return indices;
}

}  // namespace asr
