#include "core/ism/recognition_parameters.h"

#include <stdexcept>

namespace asr::ism {

ParameterErrors RecognitionParams::validate() const {
  ParameterCheck c;
  c.positive("sensitivity", sensitivity);
  c.degreesInRange("max_orientation_deviation", max_angle_deviation, 0, 180, true, false);
  return std::move(c).errors();
}

const char* toString(RaterType rater) { return rater == RaterType::Simple ? "simple" : "apo"; }

RaterType parseRaterType(const std::string& name) {
  if (name == "simple") return RaterType::Simple;
  if (name == "apo") return RaterType::Apo;
  throw std::invalid_argument("unknown rater '" + name + "' (expected simple or apo)");
}

}  // namespace asr::ism
