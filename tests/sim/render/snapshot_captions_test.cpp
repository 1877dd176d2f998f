// The captions name what a step was: an NBV with its utility, a widened cloud with its angle, a
// direct-search view with the surface points it was chosen for.
#include "sim/render/snapshot_captions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/geometry/angles.h"
#include "tests/sim/render/step_fixture.h"

namespace asr::sim {
namespace {

bool hasLine(const std::vector<TextLine>& lines, const std::string& text) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const TextLine& l) { return l.text.find(text) != std::string::npos; });
}

TEST(SnapshotCaptions, AnNbvStepShowsItsUtilityAndANarrowCloudNoWidening) {
  const StepRecord& step = testing::stepFixture().steps.front();
  const auto lines = overviewCaption(step);
  EXPECT_TRUE(hasLine(lines, "NBV utility"));
  EXPECT_FALSE(hasLine(lines, "widened by"));
  EXPECT_FALSE(hasLine(lines, "direct search view"));
}

TEST(SnapshotCaptions, AWidenedCloudShowsItsAngle) {
  StepRecord step = testing::stepFixture().steps.front();
  step.widened_by = degToRad(10);
  EXPECT_TRUE(hasLine(overviewCaption(step), "widened by 10 deg"));
}

TEST(SnapshotCaptions, ADirectSearchStepShowsItsSurfacePoints) {
  StepRecord step = testing::stepFixture().steps.front();
  step.direct_search = true;
  step.uncovered_W.assign(7, Eigen::Vector3d::Zero());
  step.promising_W.assign(2, Eigen::Vector3d::Zero());
  const auto lines = overviewCaption(step);
  EXPECT_TRUE(hasLine(lines, "direct search view"));
  EXPECT_TRUE(hasLine(lines, "uncovered surface points 7"));
  EXPECT_TRUE(hasLine(lines, "2 near predictions"));
  EXPECT_FALSE(hasLine(lines, "NBV utility"));
  EXPECT_EQ(contactSheetLabel(step).find("U = "), std::string::npos);
}

}  // namespace
}  // namespace asr::sim
