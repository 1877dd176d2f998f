#pragma once
// A predicted pose of one object of the run (paper Sec. V), by the catalogue's id: what the ISM
// predictors' output becomes at their boundary (predictionsOf), so that widening, placement on
// support surfaces, the direct search and the cloud work on ids and never map again.

#include <vector>

#include "core/episode/identity_catalogue.h"
#include "core/geometry/pose.h"
#include "core/ism/pose_predictor.h"

namespace asr {

struct Prediction {
  ObjectId object;
  Pose3 X_WO = Pose3::Identity();  // the object's pose (origin at the bottom of its box)
};

// The predictors' poses with the models' (type, instance) indices mapped to the catalogue's
// objects, in their order. Throws std::out_of_range for indices the catalogue was not made with.
std::vector<Prediction> predictionsOf(const std::vector<ism::PredictedPose>& predicted,
                                      const IdentityCatalogue& catalogue);

}  // namespace asr
