#include <gtest/gtest.h>

#include <stdexcept>

#include "core/geometry/angles.h"
#include "core/ism/recognition_parameters.h"

namespace asr::ism {
namespace {

TEST(RecognitionParams, ValidateNamesTheYamlKeys) {
  EXPECT_TRUE(RecognitionParams{}.validate().empty());
  RecognitionParams p;
  p.sensitivity = 0;
  p.max_angle_deviation = degToRad(190);  // its key is max_orientation_deviation
  const ParameterErrors e = p.validate();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].key, "sensitivity");
  EXPECT_EQ(e[1].key, "max_orientation_deviation");
  EXPECT_EQ(e[1].message, "must be in (0, 180] degrees");
  p.max_angle_deviation = degToRad(180);
  EXPECT_EQ(p.validate().size(), 1u);
}

TEST(RecognitionParams, RaterNamesRoundTrip) {
  for (RaterType r : {RaterType::Simple, RaterType::Apo}) EXPECT_EQ(parseRaterType(toString(r)), r);
  EXPECT_THROW(parseRaterType("simpel"), std::invalid_argument);
}

}  // namespace
}  // namespace asr::ism
