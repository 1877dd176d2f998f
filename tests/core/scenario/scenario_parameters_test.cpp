// validate() of the parameter structs that live with the scenario: simulation and render.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/geometry/angles.h"
#include "core/scenario/scenario.h"
#include "tests/core/common/error_keys.h"

namespace asr {
namespace {

using testing::errorKeys;

TEST(SimulationParams, ValidateNamesNestedKeys) {
  EXPECT_TRUE(SimulationParams{}.validate().empty());
  SimulationParams p;
  p.time_step_s = 0;
  p.navigation.grid_resolution_m = 0.6;
  p.detection.false_positive_rate = 1.5;
  p.laser.fov_rad = degToRad(360);  // the full circle is allowed
  p.laser.beams = 0;
  EXPECT_EQ(errorKeys(p.validate()),
            (std::vector<std::string>{"time_step", "navigation.grid_resolution",
                                      "detection.false_positive_rate", "laser.beams"}));
}

TEST(RenderParams, ValidateChecksSizesAndTheOverviewCamera) {
  EXPECT_TRUE(RenderParams{}.validate().empty());
  RenderParams p;
  p.width = 0;
  p.overview_eye = Eigen::Vector3d(1, 2, 3);
  p.overview_target = Eigen::Vector3d(1, 2, 3);
  p.overview_fovy = degToRad(180);
  EXPECT_EQ(errorKeys(p.validate()),
            (std::vector<std::string>{"width", "overview_target", "overview_fovy"}));
  EXPECT_EQ(parseOverviewFraming("room"), OverviewFraming::Room);
  EXPECT_STREQ(toString(OverviewFraming::Step), "step");
  EXPECT_THROW(parseOverviewFraming("stpe"), std::invalid_argument);
}

}  // namespace
}  // namespace asr
