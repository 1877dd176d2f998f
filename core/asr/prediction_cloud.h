#pragma once
// The cloud of predicted poses with lines of sight {(T_P, {n})} that OBJECT_SEARCH works on
// (paper Sec. VI-B, NBV_SET_POINT_CLOUD): ISM predictions get their type's lines of sight from
// the scenario, and objects whose lines are nearly all retired leave the cloud (the original,
// docs/original-system.md, State thresholds: percentageTooManyDeactivatedNormals).

#include <string>
#include <vector>

#include "core/asr/robot_interface.h"
#include "core/ism/ism_model.h"
#include "core/ism/pose_predictor.h"
#include "core/nbv/predicted_poses.h"
#include "core/scenario/scenario.h"

namespace asr {

// One NBV pose per prediction, typed by name with the scenario's lines of sight and detection
// runtime, placed at the centre of the type's bounding box (X_WO * (0, 0, size.z / 2): objects
// stand on their origin, docs/assets.md). Predictions of objects in `found` (same type and id) are left out: they are found
// already, only not in the instance that predicted them. Throws std::invalid_argument for a
// type the scenario does not declare.
nbv::PredictedPoses makePredictionCloud(const std::vector<ism::PredictedPose>& predictions,
                                        const ism::SceneModelSet& models,
                                        const Scenario& scenario,
                                        const std::vector<Detection>& found);

// Removes every object (type, instance id) whose share of retired lines over all its poses is
// >= `ratio`; objects without lines stay. Returns "type/id" of each removed object.
std::vector<std::string> dropExhaustedObjects(nbv::PredictedPoses& cloud, double ratio);

}  // namespace asr
