// RenderCamera::pixelOf: world points to pixels, against points worked out by hand and against
// where the renderer draws them.
#include "sim/render/render_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/render/renderer.h"
#include "sim/render/scene_meshes.h"

namespace asr::sim {
namespace {

// At the origin looking along world +x, so image right is world -y and image up world +z; a
// vertical field of view of 90 deg (tan 1) and aspect 2 (tan of half the horizontal one: 2) on
// 200 x 100 px.
RenderCamera handCamera() {
  return RenderCamera::lookAt({0, 0, 0}, {1, 0, 0}, M_PI / 2, 2.0, 0.1, 10.0);
}

TEST(RenderCameraPixelOf, PerspectiveMatchesHandComputedPoints) {
  const RenderCamera camera = handCamera();
  const auto pixel = [&](double x, double y, double z) {
    const auto p = camera.pixelOf({x, y, z}, 200, 100);
    EXPECT_TRUE(p.has_value());
    return p.value_or(Eigen::Vector2d(-1, -1));
  };
  const auto expectNear = [](const Eigen::Vector2d& got, double x, double y) {
    EXPECT_NEAR(got.x(), x, 1e-3);
    EXPECT_NEAR(got.y(), y, 1e-3);
  };
  expectNear(pixel(1, 0, 0), 100, 50);   // on the view axis: the centre
  expectNear(pixel(1, 0, 1), 100, 0);    // 45 deg up: the top edge
  expectNear(pixel(1, -2, 0), 200, 50);  // tan 2 to the right: the right edge
  expectNear(pixel(1, 2, -1), 0, 100);   // the bottom-left corner
  // tan 0.5 right and 0.25 up: a quarter of the half width and of the half height.
  expectNear(pixel(2, -1, 0.5), 125, 37.5);
  expectNear(pixel(4, 0, -8), 100, 150);  // below the frame: outside [0, 100]
}

TEST(RenderCameraPixelOf, PointsBehindTheEyeProjectNowhere) {
  const RenderCamera camera = handCamera();
  EXPECT_FALSE(camera.pixelOf({-1, 0, 0}, 200, 100).has_value());
  EXPECT_FALSE(camera.pixelOf({0, 1, 0}, 200, 100).has_value());  // in the eye plane
}

TEST(RenderCameraPixelOf, TopDownMapsMetresLinearly) {
  // 4 m across 200 px centred on (1, 2): 50 px a metre, world +y up in the image.
  const RenderCamera camera = RenderCamera::topDown({1, 2}, 4.0, 2.0);
  const auto p = camera.pixelOf({2, 2.5, 0.3}, 200, 100);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 150, 1e-3);
  EXPECT_NEAR(p->y(), 25, 1e-3);
  EXPECT_TRUE(camera.pixelOf({-5, 2, 0}, 200, 100).has_value());  // off the frame, not behind
}

// A small box drawn off the image centre shows where pixelOf says its centre is (no flipped axis,
// no half-pixel shift).
TEST(RenderCameraPixelOf, AgreesWithTheRenderer) {
  Renderer renderer(64, 48, 1);
  MeshLibrary library;
  SceneMeshes meshes(renderer, library);
  const RenderCamera camera =
      RenderCamera::lookAt({0, 0, 0}, {1, 0, 0}, M_PI / 3, 64.0 / 48, 0.1, 10.0);
  const Eigen::Vector3d centre_W(2.0, -0.5, 0.35);
  Pose3 X_WB = Pose3::Identity();
  X_WB.translation() = centre_W;
  renderer.beginFrame(camera, Rgba{1, 1, 1, 1});
  renderer.drawMesh(meshes.unitBox(), X_WB, Rgba{1, 0, 0, 1}, Eigen::Vector3d::Constant(0.1),
                    Shading::Unlit);
  const Image image = renderer.endFrame();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int red = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgba8 p = image.at(x, y);
      if (p.r > 200 && p.g < 60) {
        sum += Eigen::Vector2d(x + 0.5, y + 0.5);
        ++red;
      }
    }
  }
  ASSERT_GT(red, 4);
  const auto expected = camera.pixelOf(centre_W, 64, 48);
  ASSERT_TRUE(expected.has_value());
  EXPECT_GT(expected->x(), 32 + 4);  // right of and above the centre, so a flip would show
  EXPECT_LT(expected->y(), 24 - 4);
  // The box's faces are seen a little from the side, which moves their centroid by a fraction.
  EXPECT_NEAR(sum.x() / red, expected->x(), 0.75);
  EXPECT_NEAR(sum.y() / red, expected->y(), 0.75);
}

}  // namespace
}  // namespace asr::sim
