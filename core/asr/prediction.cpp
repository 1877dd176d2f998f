#include "core/asr/prediction.h"

namespace asr {

std::vector<Prediction> predictionsOf(const std::vector<ism::PredictedPose>& predicted,
                                      const IdentityCatalogue& catalogue) {
  std::vector<Prediction> out;
  out.reserve(predicted.size());
  for (const ism::PredictedPose& p : predicted)
    out.push_back({catalogue.objectOfModel(p.type, p.instance), p.X_WO});
  return out;
}

}  // namespace asr
