// The orientation set of Fig. 4: rated close to the NBV search, drawn around the pivot.
#include "sim/figures/orientation_sphere.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/nbv/candidate_sampling.h"
#include "sim/render/scene_meshes.h"
#include "tests/sim/render/golden.h"
#include "tests/sim/render/step_fixture.h"

namespace asr::sim {
namespace {

TEST(OrientationSphere, TheChosenOrientationHasTheEstimatorsUtility) {
  auto& f = testing::stepFixture();
  const StepRecord& step = f.steps.front();
  ASSERT_TRUE(step.nbv && !step.nbv->steps.empty() && step.nbv->steps.front().found);
  const nbv::IterationStep& first = step.nbv->steps.front();
  const auto rated = rateOrientations(stepProblem(step, f.map),
                                      first.best.X_WP.translation().head<2>(), first.u_max);
  EXPECT_EQ(rated.size(), nbv::reachableOrientations(step.nbv_parameters->sphere_samples,
                                                     step.nbv_parameters->ptu)
                              .size());
  // The estimator's chosen orientation is on the sphere, rated close to the estimator's reward
  // (not equal: rateView splits the azimuth into heading and pan its own way, which changes the
  // inverse costs and with them the object set chosen).
  const Eigen::Vector3d chosen = first.best.X_WP.linear().col(0);
  const RatedOrientation* match = nullptr;
  for (const RatedOrientation& o : rated) {
    if (o.axis.dot(chosen) > 1 - 1e-9) match = &o;
  }
  ASSERT_NE(match, nullptr);
  EXPECT_GT(match->utility, 0.0);
  EXPECT_NEAR(match->reward, first.best.reward, 0.1 * first.best.reward);
}

TEST(OrientationSphere, DrawsTheSamplesAndTheChosenArrow) {
  auto& f = testing::stepFixture();
  const StepScene scene{f.scenario, *f.constellation};
  const StepRecord& step = f.steps.front();
  const nbv::IterationStep& first = step.nbv->steps.front();
  const auto rated = rateOrientations(stepProblem(step, f.map),
                                      first.best.X_WP.translation().head<2>(), first.u_max);
  Renderer renderer(800, 500);
  SceneMeshes meshes(renderer, f.meshes);
  // The labels as large as fig. 4 prints them (24 px on an 800 px render).
  const LabelledImage big = renderOrientationSphere(renderer, meshes, scene, step, rated,
                                                    defaultOverviewView(f.scenario), 800, 500, 24);
  for (const PictureLabel& l : big.labels)
    EXPECT_LE(l.x + measureTextPanel(l.lines, l.style).width, 800) << l.lines.front().text;
  const LabelledImage picture = renderOrientationSphere(
      renderer, meshes, scene, step, rated, defaultOverviewView(f.scenario), 320, 200, 8);
  const Image& image = picture.image;
  EXPECT_EQ(image.width, 320);
  // The colour bar's four labels, inside the picture and apart from its pixels.
  ASSERT_EQ(picture.labels.size(), 4u);
  EXPECT_EQ(picture.labels.front().lines.front().text, "reward");
  for (const PictureLabel& l : picture.labels) {
    const PanelSize size = measureTextPanel(l.lines, l.style);
    EXPECT_GE(l.x, 0);
    EXPECT_GE(l.y, 0);
    EXPECT_LE(l.x + size.width, image.width) << l.lines.front().text;
    EXPECT_EQ(l.style.font_px, 8);
  }
  // The chosen orientation's blue arrow (style::kNextBestView) is drawn.
  EXPECT_GT(testing::countNear(image, toRgba8({0.1f, 0.3f, 0.95f, 1.0f}), 10), 20);

  StepRecord without = step;
  without.nbv.reset();
  EXPECT_THROW(renderOrientationSphere(renderer, meshes, scene, without, rated,
                                       defaultOverviewView(f.scenario), 320, 200, 8),
               std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
