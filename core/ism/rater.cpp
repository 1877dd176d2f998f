#include "core/ism/rater.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace asr::ism {
namespace {

constexpr double kApoSigmaPerBin = 0.735534;

}  // namespace

Rater::Rater(RaterType type, double bin_size, double max_angle_deviation)
    : type_(type),
      max_distance_squared_(0.75 * bin_size * bin_size),
      min_abs_dot_(std::cos(0.5 * max_angle_deviation)),
      max_angle_(max_angle_deviation),
      two_sigma_squared_(2.0 * std::pow(kApoSigmaPerBin * bin_size, 2)) {
  if (!(bin_size > 0.0) || !std::isfinite(bin_size)) {
    throw std::invalid_argument("Rater: bin size must be a positive finite number of metres, got " +
                                std::to_string(bin_size));
  }
  if (!(max_angle_deviation > 0.0 && max_angle_deviation <= std::numbers::pi)) {
    throw std::invalid_argument("Rater: max angle deviation must lie in (0, pi] rad, got " +
                                std::to_string(max_angle_deviation));
  }
}

double Rater::rate(double weight, double d2, double angle) const {
  if (type_ == RaterType::Simple) return weight;
  return weight - 1.0 + std::exp(-d2 / two_sigma_squared_) * apoOrientationScore(angle, max_angle_);
}

double apoPositionScore(double d2, double bin_size) {
  return std::exp(-d2 / (2.0 * std::pow(kApoSigmaPerBin * bin_size, 2)));
}

double apoOrientationScore(double angle, double max_angle_deviation) {
  if (angle >= 2.0 * max_angle_deviation) return 0.0;
  return 0.5 + 0.5 * std::cos(std::numbers::pi * angle / (2.0 * max_angle_deviation));
}

}  // namespace asr::ism
