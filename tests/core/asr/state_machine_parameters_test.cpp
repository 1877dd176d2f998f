#include <gtest/gtest.h>

#include <stdexcept>

#include "core/asr/asr_parameters.h"
#include "core/asr/uninformed_tour.h"
#include "core/scenario/scenario.h"
#include "tests/core/common/error_keys.h"

namespace asr {
namespace {

using testing::errorKeys;

TEST(StateMachineParameters, ValidateNamesEveryBadFieldByItsKey) {
  EXPECT_TRUE(StateMachineParameters{}.validate().empty());
  StateMachineParameters p;
  p.required_scene_confidence = 1.2;
  p.time_limit_s = 0;  // its key is time_limit
  p.viewport_angle = -0.1;
  p.importance_resampled_size = 0;
  EXPECT_EQ(errorKeys(p.validate()),
            (std::vector<std::string>{"required_scene_confidence", "time_limit", "viewport_angle",
                                      "importance_resampled_size"}));
  EXPECT_EQ(parseInstanceSelection("resampling"), InstanceSelection::Resampling);
  EXPECT_STREQ(toString(InstanceSelection::Greedy), "greedy");
  EXPECT_THROW(parseInstanceSelection("greddy"), std::invalid_argument);
}

TEST(AsrParameters, ComposeTheScenarioPartsAndRejectInvalidOnes) {
  Scenario s;
  s.parameters.state_machine.max_views = 7;
  s.parameters.recognition.sensitivity = 0.2;
  s.parameters.nbv.omega_base = 3;
  s.robot.radius = 0.4;
  const AsrParameters p = asrParametersOf(s);
  EXPECT_EQ(p.max_views, 7);
  EXPECT_EQ(p.recognition.sensitivity, 0.2);
  EXPECT_EQ(p.nbv.omega_base, 3);
  EXPECT_DOUBLE_EQ(p.nbv.robot_radius, 0.4 + s.parameters.nbv.clearance);
  s.parameters.nbv.omega_utility = 0;
  EXPECT_THROW(asrParametersOf(s), std::invalid_argument);
}

TEST(UninformedSearchParams, ValidateNamesEveryBadField) {
  EXPECT_TRUE(UninformedSearchParams{}.validate().empty());
  UninformedSearchParams p;
  p.grid_spacing = 0;
  p.view_spacing = -1.0;
  p.max_views = 0;
  EXPECT_EQ(errorKeys(p.validate()),
            (std::vector<std::string>{"grid_spacing", "view_spacing", "max_views"}));
}

}  // namespace
}  // namespace asr
