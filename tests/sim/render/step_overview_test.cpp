// The step overview: its framing shows the step's content from the configured direction, and
// predicted poses inside the NBV keep their type's colour while those outside are greyed.
#include "sim/render/step_overview.h"

#include <gtest/gtest.h>

#include "sim/render/snapshot_style.h"
#include "tests/sim/render/golden.h"
#include "tests/sim/render/step_fixture.h"

namespace asr::sim {
namespace {

StepScene sceneOf(const testing::StepFixture& f) { return {f.scenario, *f.constellation}; }

TEST(StepOverview, StepFramingKeepsTheDirectionAndShowsTheContent) {
  const auto& f = testing::stepFixture();
  const StepScene scene = sceneOf(f);
  const StepRecord& step = f.steps.front();
  const OverviewView base = defaultOverviewView(f.scenario);
  const double aspect = 1.25;
  const OverviewView v = stepOverviewView(scene, step, base, 500, 400);
  const Eigen::Vector3d d0 = (base.eye_W - base.target_W).normalized();
  const Eigen::Vector3d d1 = (v.eye_W - v.target_W).normalized();
  EXPECT_TRUE(d0.isApprox(d1, 1e-9));
  EXPECT_LT((v.eye_W - v.target_W).norm(), (base.eye_W - base.target_W).norm());
  const RenderCamera cam = RenderCamera::lookAt(v.eye_W, v.target_W, v.fovy, aspect, 0.05, 100);
  const auto inFrame = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector4f clip =
        cam.projectionMatrix() * cam.viewMatrix() * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
    return clip.w() > 0 && std::abs(clip.x()) <= clip.w() && std::abs(clip.y()) <= clip.w();
  };
  for (const auto& p : step.predictions->poses()) EXPECT_TRUE(inFrame(p.X_WB.translation()));
  EXPECT_TRUE(inFrame(step.cameras_before.X_WP.translation()));
  EXPECT_TRUE(inFrame(Eigen::Vector3d(step.before.x, step.before.y, 0)));
}

// Saturated pixels of the purple box's hue: more when its predictions lie inside the NBV.
TEST(StepOverview, PredictionsInsideTheNbvKeepTheirColour) {
  auto& f = testing::stepFixture("C1", 1, 480, 360, 160);
  const StepScene scene = sceneOf(f);
  StepRecord step = f.steps.front();
  ASSERT_TRUE(step.nbv && step.nbv->found);
  // Twelve purple predictions at the centre of the NBV's frustums, or 1 m beside them.
  const auto frustum = nbvStereoFrustum(step);
  ASSERT_TRUE(frustum.has_value());
  const nbv::NbvParameters& params = *step.nbv_parameters;
  const FrustumParams& fp = params.frustum;
  const Eigen::Vector3d centre =
      step.nbv->best.X_WP * Eigen::Vector3d(0.5 * (fp.ncp + fp.fcp), 0, 0);
  ASSERT_TRUE(frustum->contains(centre, params.stereo_mode));
  const auto purpleRich = [&](const Eigen::Vector3d& at) {
    nbv::PredictedPoses poses;
    const ObjectType* purple = f.scenario.findType("box_purple");
    const int t =
        poses.addType({purple->name, {}, 3.0, step.catalogue->findType("box_purple")->value});
    for (int i = 0; i < 12; ++i) {
      poses.addPose(t, "1", makePlanarPose(at.x() + 0.01 * i, at.y(), 0.3 * i, at.z()));
    }
    StepRecord s = step;
    s.seen_from_nbv = posesSeenFromNbv(poses, *step.nbv, params);
    s.predictions = std::make_shared<const nbv::PredictedPoses>(std::move(poses));
    s.scenes.clear();
    s.detected.clear();
    Renderer renderer(480, 360);
    SceneMeshes meshes(renderer, f.meshes);
    const Image image = renderStepOverview(
        renderer, meshes, scene, s,
        stepOverviewView(scene, s, defaultOverviewView(f.scenario), 480, 360), 480, 360);
    int n = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      const int r = image.rgba[i], g = image.rgba[i + 1], b = image.rgba[i + 2];
      n += (b - g > 60 && r - g > 40) ? 1 : 0;  // purple: red and blue well above green
    }
    return n;
  };
  const Eigen::Vector3d beside = centre + Eigen::Vector3d(0, 0, 1.0);
  ASSERT_FALSE(frustum->contains(beside, params.stereo_mode));
  EXPECT_GT(purpleRich(centre), purpleRich(beside) + 20);
}

// A reference constellation (paper Fig. 9) shows as ghosts whose box edges are opaque ghost
// blue: moved 5 cm, they stand apart from the objects.
TEST(StepOverview, GhostsOfAReferenceShowTheirEdges) {
  auto& f = testing::stepFixture("C1", 1, 480, 360, 160);
  const StepScene scene = sceneOf(f);
  const StepRecord& step = f.steps.front();
  Constellation moved = *f.constellation;
  for (PlacedObject& o : moved.objects) o.X_WO.translation().x() += 0.05;
  Renderer renderer(480, 360);
  SceneMeshes meshes(renderer, f.meshes);
  const OverviewView view =
      stepOverviewView(scene, step, defaultOverviewView(f.scenario), 480, 360);
  const Rgba8 edge = toRgba8({style::kGhost.r, style::kGhost.g, style::kGhost.b, 1.0f});
  const Image plain = renderStepOverview(renderer, meshes, scene, step, view, 480, 360);
  const Image ghosts = renderStepOverview(renderer, meshes, scene, step, view, 480, 360, &moved);
  EXPECT_GT(testing::countNear(ghosts, edge, 12), testing::countNear(plain, edge, 12) + 40);
}

}  // namespace
}  // namespace asr::sim
