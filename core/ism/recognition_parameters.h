#pragma once
// The recogniser's parameters (paper Sec. IV-B): a scenario's `parameters.recognition` section
// (docs/scenario-format.md) and the options of `asr recognize`. Metres and radians.

#include <string>

#include "core/common/parameter_check.h"

namespace asr::ism {

enum class RaterType {
  Simple,  // every supporting object contributes its full weight
  Apo,     // the weight is reduced by the back-projection error (position and orientation)
};

struct RecognitionParams {
  double sensitivity = 0.1;  // bin edge b (m); also the back-projection tolerance √3/2·b
  // θ_max (rad), 30°: back-projection tolerance; key max_orientation_deviation
  double max_angle_deviation = 0.5235987755982988;
  RaterType rater = RaterType::Simple;
  bool self_vote_check = false;  // only reference self-votes may be origins where present

  // Every bad field under its key in the `recognition:` section; empty when valid.
  ParameterErrors validate() const;
};

const char* toString(RaterType rater);  // "simple" | "apo"
// Inverse of toString; throws std::invalid_argument listing the accepted names.
RaterType parseRaterType(const std::string& name);

}  // namespace asr::ism
