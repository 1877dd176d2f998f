#pragma once
// The cloud of predicted poses with lines of sight {(T_P, {n})} that OBJECT_SEARCH works on
// (paper Sec. VI-B, NBV_SET_POINT_CLOUD): ISM predictions get their type's lines of sight from
// the run's catalogue, and objects whose lines are nearly all retired leave the cloud (the
// original, docs/original-system.md, State thresholds: percentageTooManyDeactivatedNormals). The
// cloud's types and poses carry the catalogue's ids (nbv::PoseType::id,
// nbv::PredictedPose::object), so the loop never looks a type up by name.

#include <vector>

#include "core/asr/prediction.h"
#include "core/episode/identity_catalogue.h"
#include "core/episode/robot_interface.h"
#include "core/nbv/predicted_poses.h"

namespace asr {

// One NBV pose per prediction, with its type's lines of sight and detection runtime, placed at
// the centre of the type's bounding box (X_WO * (0, 0, size.z / 2): objects stand on their
// origin, docs/assets.md). Predictions of objects in `found` are left out: they are found
// already, only not in the instance that predicted them. Throws std::out_of_range for a
// prediction of an object the catalogue was not made with.
nbv::PredictedPoses makePredictionCloud(const std::vector<Prediction>& predictions,
                                        const IdentityCatalogue& catalogue,
                                        const std::vector<Detection>& found);

// Removes every object whose share of retired lines over all its poses is >= `ratio`; objects
// without lines stay. Returns the removed objects, by id.
std::vector<ObjectId> dropExhaustedObjects(nbv::PredictedPoses& cloud, double ratio);

// The catalogue type of cloud type `index`.
TypeId typeIdOf(const nbv::PredictedPoses& cloud, int index);
// The catalogue types of cloud types `indices`, in their order.
std::vector<TypeId> typeIdsOf(const nbv::PredictedPoses& cloud, const std::vector<int>& indices);
// Indices in `cloud` of the types of `types` it has (types it lacks are skipped), in their order.
std::vector<int> typeIndices(const nbv::PredictedPoses& cloud, const std::vector<TypeId>& types);

}  // namespace asr
