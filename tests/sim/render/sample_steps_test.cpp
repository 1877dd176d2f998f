// The sample search the picture tests and the benchmark draw: a consistent story, step by step.
#include "tests/support/sample_steps.h"

#include <gtest/gtest.h>

#include "core/geometry/stereo_frustum.h"
#include "core/nbv/nbv_parameters.h"
#include "tests/sim/render/step_fixture.h"

namespace asr::sim {
namespace {

TEST(SampleSearch, FindsObjectsStepByStep) {
  const auto& f = testing::stepFixture();
  ASSERT_GE(f.steps.size(), 2u);
  const auto params = nbv::NbvParameters(f.scenario.parameters.nbv, f.scenario.robot);
  std::size_t found = 0;
  for (std::size_t i = 0; i < f.steps.size(); ++i) {
    const StepRecord& s = f.steps[i];
    EXPECT_EQ(s.step, static_cast<int>(i) + 1);
    ASSERT_TRUE(s.nbv && s.nbv->found);
    EXPECT_FALSE(s.nbv->steps.empty());
    EXPECT_FALSE(s.searched_types.empty());
    EXPECT_EQ(s.path_W.size(), i + 2);  // the start, then one position per step
    EXPECT_TRUE(s.cameras_reached.X_WP.isApprox(s.nbv->best.X_WP, 1e-9));
    const StereoFrustum seen(s.cameras_reached.X_WP, params.mount.stereo_baseline, params.frustum);
    for (const Detection& d : s.detected) {
      EXPECT_TRUE(seen.contains(d.X_WO.translation(), params.stereo_mode))
          << s.catalogue->objectName(d.object);
    }
    if (i > 0) {  // nothing found earlier is still predicted
      for (const Detection& e : f.steps[i - 1].found)
        for (const auto& p : s.predictions->poses()) EXPECT_NE(p.object, e.object.value);
    }
    found += s.detected.size();
    EXPECT_EQ(s.found.size(), found);
    if (i > 0) {
      EXPECT_GT(s.sim_time_s, f.steps[i - 1].sim_time_s);
      EXPECT_LT(s.predictions->size(), f.steps[i - 1].predictions->size() + 1);
    }
    // Which poses the NBV sees is recorded with the step, pose by pose.
    ASSERT_EQ(s.seen_from_nbv.size(), s.predictions->size());
    const StereoFrustum nbv_view(s.nbv->best.X_WP, params.mount.stereo_baseline, params.frustum);
    for (std::size_t k = 0; k < s.predictions->size(); ++k)
      EXPECT_EQ(
          s.seen_from_nbv[k] != 0,
          nbv_view.contains(s.predictions->poses()[k].X_WB.translation(), params.stereo_mode));
    ASSERT_EQ(s.scenes.size(), 1u);
    EXPECT_EQ(s.scenes[0].matched.size(), found);
    EXPECT_EQ(s.scenes[0].missing, static_cast<int>(f.constellation->objects.size() - found));
  }
  EXPECT_GT(found, 0u);
}

TEST(SampleSearch, SameSeedSameSteps) {
  const auto& f = testing::stepFixture();
  SampleSearchSpec spec;
  spec.max_steps = 2;
  const auto a = sampleSearch(f.scenario, *f.constellation, f.map, spec, 11);
  const auto b = sampleSearch(f.scenario, *f.constellation, f.map, spec, 11);
  const auto c = sampleSearch(f.scenario, *f.constellation, f.map, spec, 12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].predictions->poses().front().X_WB.matrix(),
              b[i].predictions->poses().front().X_WB.matrix());
    EXPECT_EQ(a[i].reached.x, b[i].reached.x);
  }
  EXPECT_NE(a[0].predictions->poses().front().X_WB.matrix(),
            c[0].predictions->poses().front().X_WB.matrix());
}

}  // namespace
}  // namespace asr::sim
