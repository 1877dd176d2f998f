// Instanced meshes and frames smaller than the renderer's buffer (sim/render/renderer.h).
#include <gtest/gtest.h>

#include <numbers>

#include "sim/assets/mesh.h"
#include "sim/render/renderer.h"

namespace asr::sim {
namespace {

const Rgba kBackground{0.2f, 0.4f, 0.6f, 1.0f};

RenderCamera camera(double aspect) {
  return RenderCamera::lookAt({-1.5, -1.0, 1.2}, {0.5, 0.0, 0.2}, 60.0 * std::numbers::pi / 180,
                              aspect, 0.05, 20.0);
}

std::vector<MeshInstance> threeBoxes(float alpha = 1.0f) {
  return {{makePlanarPose(0.0, 0.0, 0.3, 0.1), {1.0f, 0.1f, 0.1f, alpha}, {1, 1, 1}},
          {makePlanarPose(0.6, 0.3, -0.4, 0.2), {0.1f, 0.8f, 0.2f, alpha}, {0.5, 2.0, 1.0}},
          {makePlanarPose(0.2, -0.5, 1.0, 0.0), {0.2f, 0.3f, 0.9f, alpha}, {1.5, 1.0, 0.5}}};
}

int maxDifference(const Image& a, const Image& b) {
  int worst = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
  }
  return worst;
}

TEST(Renderer, InstancesLookLikeSingleDraws) {
  for (float alpha : {1.0f, 0.5f}) {
    Renderer renderer(64, 48);
    const MeshId box = renderer.upload(makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
    renderer.beginFrame(camera(renderer.aspect()), kBackground);
    for (const MeshInstance& i : threeBoxes(alpha))
      renderer.drawMesh(box, i.X_WO, i.color, i.scale);
    const Image single = renderer.endFrame();
    renderer.beginFrame(camera(renderer.aspect()), kBackground);
    renderer.drawMeshInstances(box, threeBoxes(alpha));
    const Image instanced = renderer.endFrame();
    ASSERT_EQ(single.rgba.size(), instanced.rgba.size());
    EXPECT_LE(maxDifference(single, instanced), 2) << "alpha " << alpha;
    EXPECT_NE(single, Image(64, 48, toRgba8(kBackground)));
  }
}

TEST(Renderer, InstancedDrawLeavesPlainDrawsAlone) {
  Renderer renderer(64, 48);
  const MeshId box = renderer.upload(makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
  const auto plain = [&] {
    renderer.beginFrame(camera(renderer.aspect()), kBackground);
    renderer.drawMesh(box, Pose3::Identity(), {0.9f, 0.9f, 0.1f, 1.0f});
    return renderer.endFrame();
  };
  const Image before = plain();
  renderer.beginFrame(camera(renderer.aspect()), kBackground);
  renderer.drawMeshInstances(box, threeBoxes());
  renderer.endFrame();
  EXPECT_EQ(plain(), before);
}

TEST(Renderer, RejectsBadInstances) {
  Renderer renderer(16, 16);
  const MeshId box = renderer.upload(makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
  EXPECT_THROW(renderer.drawMeshInstances(box, threeBoxes()), std::logic_error);  // no frame
  renderer.beginFrame(camera(1.0), kBackground);
  EXPECT_THROW(renderer.drawMeshInstances(box + 1, threeBoxes()), std::out_of_range);
  auto bad = threeBoxes();
  bad[1].scale.y() = 0;
  EXPECT_THROW(renderer.drawMeshInstances(box, bad), std::invalid_argument);
  renderer.endFrame();
}

// A 32 x 24 frame of a 64 x 48 renderer is the picture a 32 x 24 renderer draws, and a full
// frame afterwards is unaffected by it.
TEST(Renderer, SmallerFramesShareTheBuffer) {
  Renderer big(64, 48);
  Renderer small(32, 24);
  const auto draw = [&](Renderer& r, int w, int h) {
    const MeshId box = r.upload(makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
    r.beginFrame(camera(static_cast<double>(w) / h), kBackground, w, h);
    r.drawMeshInstances(box, threeBoxes());
    r.drawLines({{-1, 0, 0}, {1, 0, 0}}, {1, 1, 1, 1}, 2.0f);
    return r.endFrame();
  };
  const Image reference_full = draw(big, 64, 48);
  const Image part = draw(big, 32, 24);
  EXPECT_EQ(part.width, 32);
  EXPECT_EQ(part.height, 24);
  EXPECT_EQ(part, draw(small, 32, 24));
  EXPECT_EQ(draw(big, 64, 48), reference_full);
}

TEST(Renderer, RejectsFramesLargerThanItsBuffer) {
  Renderer renderer(32, 24);
  EXPECT_THROW(renderer.beginFrame(camera(1.0), kBackground, 33, 24), std::invalid_argument);
  EXPECT_THROW(renderer.beginFrame(camera(1.0), kBackground, 32, 0), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
