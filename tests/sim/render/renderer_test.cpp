#include "sim/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sim/assets/mesh.h"
#include "sim/render/image_io.h"
#include "sim/render/shaders.h"

namespace asr::sim {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr double kFovy = 60.0 * std::numbers::pi / 180.0;
// Exact 8-bit values, so cleared pixels compare equal without rounding questions.
const Rgba kBackground{51.0f / 255.0f, 102.0f / 255.0f, 153.0f / 255.0f, 1.0f};
const Rgba8 kBackground8{51, 102, 153, 255};
const Rgba kRed{1.0f, 0.0f, 0.0f, 1.0f};

// Camera at the world origin with the camera frame equal to the world frame: it looks along
// world +x, +y is left in the image and +z up.
RenderCamera originCamera(double yaw = 0.0) {
  return RenderCamera::perspective(makePlanarPose(0.0, 0.0, yaw), kFovy,
                                   static_cast<double>(kWidth) / kHeight, 0.05, 20.0);
}

Image renderBoxAt(Renderer& renderer, const Eigen::Vector3d& position_W,
                  const RenderCamera& camera) {
  const MeshId box = renderer.upload(makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
  renderer.beginFrame(camera, kBackground);
  renderer.drawMesh(box, makePlanarPose(position_W.x(), position_W.y(), 0.3, position_W.z()), kRed);
  return renderer.endFrame();
}

// Mean pixel position of everything that is not background; false if there is none.
bool foregroundCentroid(const Image& image, double& x, double& y) {
  double sx = 0.0, sy = 0.0;
  int n = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      if (!(image.at(u, v) == kBackground8)) {
        sx += u;
        sy += v;
        ++n;
      }
    }
  }
  if (n == 0) return false;
  x = sx / n;
  y = sy / n;
  return true;
}

int countForeground(const Image& image) {
  int n = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      n += image.at(u, v) == kBackground8 ? 0 : 1;
    }
  }
  return n;
}

TEST(OsMesaContext, ReportsCoreProfileAtLeast33) {
  const auto context = makeOsMesaContext(8, 8);
  int major = 0, minor = 0;
  ASSERT_EQ(std::sscanf(context->versionString().c_str(), "%d.%d", &major, &minor), 2)
      << context->versionString();
  EXPECT_GE(major * 10 + minor, 33) << context->versionString();
  EXPECT_NE(context->versionString().find("Core"), std::string::npos) << context->versionString();
  EXPECT_FALSE(context->rendererString().empty());
  EXPECT_EQ(context->width(), 8);
  EXPECT_EQ(context->height(), 8);
}

TEST(OsMesaContext, RejectsEmptySize) {
  EXPECT_THROW(makeOsMesaContext(0, 10), std::invalid_argument);
}

TEST(Renderer, UsesRequestedMultisampling) {
  EXPECT_EQ(Renderer(kWidth, kHeight, 4).msaaSamples(), 4);
  EXPECT_EQ(Renderer(kWidth, kHeight, 1).msaaSamples(), 1);
}

TEST(Renderer, BoxInFrontIsLitRedAndCornersAreBackground) {
  Renderer renderer(kWidth, kHeight);
  const Image image = renderBoxAt(renderer, {1.0, 0.0, 0.0}, originCamera());
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  const Rgba8 centre = image.at(kWidth / 2, kHeight / 2);
  EXPECT_GT(centre.r, 150);
  EXPECT_LT(centre.g, 80);
  EXPECT_LT(centre.b, 80);
  EXPECT_EQ(centre.a, 255);
  EXPECT_EQ(image.at(0, 0), kBackground8);
  EXPECT_EQ(image.at(kWidth - 1, 0), kBackground8);
  EXPECT_EQ(image.at(0, kHeight - 1), kBackground8);
  EXPECT_EQ(image.at(kWidth - 1, kHeight - 1), kBackground8);
}

TEST(Renderer, CameraTurnedAwaySeesOnlyBackground) {
  Renderer renderer(kWidth, kHeight);
  const Image image = renderBoxAt(renderer, {1.0, 0.0, 0.0}, originCamera(std::numbers::pi));
  EXPECT_EQ(countForeground(image), 0);
}

TEST(Renderer, BoxAboveViewAxisLandsInTopHalf) {
  Renderer renderer(kWidth, kHeight);
  double x = 0.0, y = 0.0;
  ASSERT_TRUE(foregroundCentroid(renderBoxAt(renderer, {2.0, 0.0, 0.5}, originCamera()), x, y));
  EXPECT_LT(y, kHeight / 2.0 - 5.0);
  EXPECT_NEAR(x, kWidth / 2.0, 3.0);
}

TEST(Renderer, BoxOnCameraLeftLandsInLeftHalf) {
  Renderer renderer(kWidth, kHeight);
  double x = 0.0, y = 0.0;
  ASSERT_TRUE(foregroundCentroid(renderBoxAt(renderer, {2.0, 0.5, 0.0}, originCamera()), x, y));
  EXPECT_LT(x, kWidth / 2.0 - 5.0);
  EXPECT_NEAR(y, kHeight / 2.0, 3.0);
}

TEST(Renderer, LookAtMatchesEquivalentPose) {
  Renderer renderer(kWidth, kHeight);
  const double aspect = renderer.aspect();
  // Looking from +y towards the origin: the camera's left is world +x.
  const RenderCamera look =
      RenderCamera::lookAt({0.0, 3.0, 0.0}, {0.0, 0.0, 0.0}, kFovy, aspect, 0.05, 20.0);
  const RenderCamera pose = RenderCamera::perspective(
      makePlanarPose(0.0, 3.0, -std::numbers::pi / 2.0), kFovy, aspect, 0.05, 20.0);
  EXPECT_TRUE(look.viewMatrix().isApprox(pose.viewMatrix(), 1e-6f));
  double x = 0.0, y = 0.0;
  ASSERT_TRUE(foregroundCentroid(renderBoxAt(renderer, {0.8, 0.0, 0.0}, look), x, y));
  EXPECT_LT(x, kWidth / 2.0 - 5.0);
}

TEST(Renderer, TopDownShowsWorldYUpAndXRight) {
  Renderer renderer(kWidth, kHeight);
  const RenderCamera map = RenderCamera::topDown({0.0, 0.0}, 4.0, renderer.aspect());
  double x = 0.0, y = 0.0;
  ASSERT_TRUE(foregroundCentroid(renderBoxAt(renderer, {1.0, 0.6, 0.2}, map), x, y));
  // 4 m across 64 px: 16 px per metre from the image centre.
  EXPECT_NEAR(x, kWidth / 2.0 + 16.0, 1.5);
  EXPECT_NEAR(y, kHeight / 2.0 - 0.6 * 16.0, 1.5);
}

TEST(Renderer, RendersAreDeterministic) {
  Renderer first(kWidth, kHeight);
  Renderer second(kWidth, kHeight);
  const Image a = renderBoxAt(first, {1.2, 0.1, 0.05}, originCamera());
  const Image b = renderBoxAt(first, {1.2, 0.1, 0.05}, originCamera());
  const Image c = renderBoxAt(second, {1.2, 0.1, 0.05}, originCamera());
  EXPECT_GT(countForeground(a), 0);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

TEST(Renderer, NearerBoxHidesFartherOne) {
  Renderer renderer(kWidth, kHeight);
  const MeshId box = renderer.upload(makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
  renderer.beginFrame(originCamera(), kBackground);
  renderer.drawMesh(box, makePlanarPose(1.0, 0.0, 0.0), kRed);
  renderer.drawMesh(box, makePlanarPose(2.0, 0.0, 0.0), {0.0f, 1.0f, 0.0f, 1.0f},
                    Eigen::Vector3d(1.0, 3.0, 3.0));
  const Image image = renderer.endFrame();
  const Rgba8 centre = image.at(kWidth / 2, kHeight / 2);
  EXPECT_GT(centre.r, 150);
  EXPECT_LT(centre.g, 80);
  // The scaled green box is wider than the red one and shows beside it.
  EXPECT_GT(image.at(kWidth / 2 + 12, kHeight / 2).g, 100);
}

TEST(Renderer, VertexColoursMultiplyTheDrawColour) {
  Renderer renderer(kWidth, kHeight);
  TriangleMesh mesh = makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f));
  mesh.colors.assign(mesh.positions.size(), Eigen::Vector4f(0.0f, 1.0f, 0.0f, 1.0f));
  const MeshId box = renderer.upload(mesh);
  renderer.beginFrame(originCamera(), kBackground);
  renderer.drawMesh(box, makePlanarPose(1.0, 0.0, 0.0), {1.0f, 1.0f, 1.0f, 1.0f});
  const Rgba8 centre = renderer.endFrame().at(kWidth / 2, kHeight / 2);
  EXPECT_LT(centre.r, 10);
  EXPECT_GT(centre.g, 150);
  EXPECT_LT(centre.b, 10);
}

TEST(Renderer, TransparentTrianglesBlendOverOpaqueGeometryDrawnLater) {
  Renderer renderer(kWidth, kHeight);
  const MeshId box = renderer.upload(makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
  const std::vector<Eigen::Vector3d> quad = {{0.5, 1.0, -1.0}, {0.5, -1.0, -1.0}, {0.5, -1.0, 1.0},
                                             {0.5, 1.0, -1.0}, {0.5, -1.0, 1.0},  {0.5, 1.0, 1.0}};
  renderer.beginFrame(originCamera(), {0.0f, 0.0f, 0.0f, 1.0f});
  // Called first, drawn last: the box behind the white veil still shows through it.
  renderer.drawTriangles(quad, {1.0f, 1.0f, 1.0f, 0.5f});
  renderer.drawMesh(box, makePlanarPose(1.0, 0.0, 0.0), kRed);
  const Image image = renderer.endFrame();

  const Rgba8 veil = image.at(2, 2);  // white at alpha 0.5 over black
  EXPECT_NEAR(veil.r, 128, 2);
  EXPECT_NEAR(veil.g, 128, 2);
  EXPECT_NEAR(veil.b, 128, 2);
  EXPECT_EQ(veil.a, 255);
  const Rgba8 centre = image.at(kWidth / 2, kHeight / 2);
  EXPECT_GT(centre.r, 200);
  EXPECT_GT(centre.r, centre.g + 60);
  EXPECT_NEAR(centre.g, 128, 2);
}

TEST(Renderer, TransparentTriangleBehindOpaqueBoxIsHidden) {
  Renderer renderer(kWidth, kHeight);
  const MeshId box = renderer.upload(makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
  const std::vector<Eigen::Vector3d> quad = {{3.0, 3.0, -3.0}, {3.0, -3.0, -3.0}, {3.0, -3.0, 3.0},
                                             {3.0, 3.0, -3.0}, {3.0, -3.0, 3.0},  {3.0, 3.0, 3.0}};
  renderer.beginFrame(originCamera(), kBackground);
  renderer.drawMesh(box, makePlanarPose(1.0, 0.0, 0.0), kRed);
  renderer.drawTriangles(quad, {0.0f, 1.0f, 0.0f, 0.5f});
  const Image image = renderer.endFrame();
  EXPECT_LT(image.at(kWidth / 2, kHeight / 2).g, 80);
  EXPECT_GT(image.at(2, 2).g, kBackground8.g + 20);
}

TEST(Renderer, LinesHaveTheRequestedPixelWidth) {
  Renderer renderer(kWidth, kHeight);
  const Rgba8 green{0, 255, 0, 255};
  renderer.beginFrame(originCamera(), kBackground);
  // A horizontal segment across the whole view, through the view axis.
  renderer.drawLines({{2.0, 5.0, 0.0}, {2.0, -5.0, 0.0}}, {0.0f, 1.0f, 0.0f, 1.0f}, 3.0f);
  const Image image = renderer.endFrame();
  for (int u : {4, kWidth / 2, kWidth - 5}) {
    int covered = 0;
    for (int v = 0; v < kHeight; ++v) {
      covered += image.at(u, v) == green ? 1 : 0;
    }
    EXPECT_GE(covered, 2) << "column " << u;
    EXPECT_LE(covered, 4) << "column " << u;
  }
  EXPECT_EQ(image.at(kWidth / 2, 2), kBackground8);
}

TEST(Renderer, LineThroughTheCameraIsClippedNotLost) {
  Renderer renderer(kWidth, kHeight);
  renderer.beginFrame(originCamera(), kBackground);
  // Starts behind the camera, ends in front, below the view axis.
  renderer.drawLines({{-2.0, 0.0, -0.3}, {4.0, 0.0, -0.3}}, {1.0f, 1.0f, 0.0f, 1.0f}, 2.0f);
  const Image image = renderer.endFrame();
  double x = 0.0, y = 0.0;
  ASSERT_TRUE(foregroundCentroid(image, x, y));
  EXPECT_GT(y, kHeight / 2.0);
  EXPECT_NEAR(x, kWidth / 2.0, 2.0);
}

TEST(Renderer, MultisamplingSmoothsEdges) {
  // A white triangle on black: without MSAA every pixel is one or the other.
  const std::vector<Eigen::Vector3d> triangle = {
      {2.0, 0.7, -0.5}, {2.0, -0.6, -0.4}, {2.0, 0.1, 0.6}};
  const auto intermediatePixels = [&](int samples, Antialiasing aa = Antialiasing::Msaa) {
    Renderer renderer(kWidth, kHeight, samples);
    renderer.beginFrame(originCamera(), {0.0f, 0.0f, 0.0f, 1.0f}, kWidth, kHeight, aa);
    renderer.drawTriangles(triangle, {1.0f, 1.0f, 1.0f, 1.0f});
    const Image image = renderer.endFrame();
    int n = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      n += image.rgba[i] != 0 && image.rgba[i] != 255 ? 1 : 0;
    }
    return n;
  };
  EXPECT_EQ(intermediatePixels(1), 0);
  EXPECT_GT(intermediatePixels(4), 10);
  EXPECT_EQ(intermediatePixels(4, Antialiasing::None), 0);
}

TEST(Renderer, FramesWithAndWithoutMsaaShareOneContext) {
  Renderer renderer(kWidth, kHeight, 4);
  const std::vector<Eigen::Vector3d> triangle = {
      {2.0, 0.7, -0.5}, {2.0, -0.6, -0.4}, {2.0, 0.1, 0.6}};
  const auto frame = [&](Antialiasing aa) {
    renderer.beginFrame(originCamera(), kBackground, kWidth, kHeight, aa);
    renderer.drawTriangles(triangle, {1.0f, 1.0f, 1.0f, 1.0f});
    return renderer.endFrame();
  };
  const Image smooth = frame(Antialiasing::Msaa);
  const Image sharp = frame(Antialiasing::None);
  EXPECT_EQ(frame(Antialiasing::Msaa).rgba, smooth.rgba);
  EXPECT_EQ(frame(Antialiasing::None).rgba, sharp.rgba);
  EXPECT_NE(smooth.rgba, sharp.rgba);
  // The same triangle either way: its centroid moves by less than a pixel.
  double xs = 0, ys = 0, xh = 0, yh = 0;
  ASSERT_TRUE(foregroundCentroid(smooth, xs, ys));
  ASSERT_TRUE(foregroundCentroid(sharp, xh, yh));
  EXPECT_NEAR(xs, xh, 1.0);
  EXPECT_NEAR(ys, yh, 1.0);
}

TEST(Renderer, MatchesGoldenImage) {
  Renderer renderer(kWidth, kHeight);
  const MeshId box = renderer.upload(makeBoxMesh(Eigen::Vector3f(0.4f, 0.3f, 0.2f)));
  const RenderCamera camera = RenderCamera::lookAt({-1.0, -1.2, 1.1}, {0.3, 0.0, 0.0}, kFovy,
                                                   renderer.aspect(), 0.05, 20.0);
  renderer.beginFrame(camera, kBackground);
  renderer.drawMesh(box, makePlanarPose(0.0, 0.0, 0.4, 0.1), kRed);
  renderer.drawMesh(box, makePlanarPose(0.7, 0.2, -0.3, 0.1), {0.2f, 0.8f, 0.3f, 1.0f});
  renderer.drawLines({{-1.0, 0.0, 0.0}, {1.5, 0.0, 0.0}, {0.0, -1.0, 0.0}, {0.0, 1.5, 0.0}},
                     {1.0f, 1.0f, 1.0f, 1.0f}, 1.5f);
  renderer.drawTriangles({{0.0, 0.0, 0.5}, {1.0, 0.0, 0.5}, {0.5, 0.8, 0.5}},
                         {1.0f, 1.0f, 0.0f, 0.4f});
  const Image image = renderer.endFrame();

  const std::string golden = std::string(ASR_TEST_DATA_DIR) + "/render/golden_scene.png";
  // Regenerate after an intended change of the renderer's look: ASR_UPDATE_GOLDEN=1.
  if (std::getenv("ASR_UPDATE_GOLDEN") != nullptr) {
    std::filesystem::create_directories(std::filesystem::path(golden).parent_path());
    writePng(image, golden);
  }
  const Image expected = readPng(golden);
  ASSERT_EQ(expected.width, image.width);
  ASSERT_EQ(expected.height, image.height);
  // Tolerant of rasteriser differences between Mesa versions at anti-aliased edges.
  int differing = 0;
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    differing += std::abs(int(image.rgba[i]) - int(expected.rgba[i])) > 24 ? 1 : 0;
  }
  EXPECT_LE(differing, static_cast<int>(image.rgba.size() / 100));
}

TEST(Renderer, RejectsMisuse) {
  Renderer renderer(kWidth, kHeight);
  const MeshId box = renderer.upload(makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
  EXPECT_THROW(renderer.drawMesh(box, Pose3::Identity(), kRed), std::logic_error);
  EXPECT_THROW(renderer.endFrame(), std::logic_error);

  TriangleMesh broken = makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f));
  broken.indices.back() = static_cast<std::uint32_t>(broken.positions.size());
  EXPECT_THROW(renderer.upload(broken), std::invalid_argument);
  broken = makeBoxMesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f));
  broken.normals.pop_back();
  EXPECT_THROW(renderer.upload(broken), std::invalid_argument);

  renderer.beginFrame(originCamera(), kBackground);
  EXPECT_THROW(renderer.beginFrame(originCamera(), kBackground), std::logic_error);
  EXPECT_THROW(renderer.drawMesh(box + 1, Pose3::Identity(), kRed), std::out_of_range);
  EXPECT_THROW(renderer.drawMesh(box, Pose3::Identity(), kRed, Eigen::Vector3d(1.0, 0.0, 1.0)),
               std::invalid_argument);
  EXPECT_THROW(renderer.drawLines({{0.0, 0.0, 0.0}}, kRed), std::invalid_argument);
  EXPECT_THROW(renderer.drawTriangles({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, kRed),
               std::invalid_argument);
  EXPECT_NO_THROW(renderer.endFrame());
}

TEST(Shaders, CompileErrorsCarryTheInfoLog) {
  const auto context = makeOsMesaContext(8, 8);
  const ShaderSources broken{kFlatShader.vertex, nullptr,
                             "#version 330 core\nout vec4 c;\nvoid main() { c = undefined_x; }\n"};
  try {
    buildProgram(broken, "broken");
    FAIL() << "a broken fragment shader compiled";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("broken"), std::string::npos) << message;
    EXPECT_NE(message.find("fragment"), std::string::npos) << message;
    EXPECT_NE(message.find("undefined_x"), std::string::npos) << message;
  }
}

TEST(RenderCamera, RejectsInvalidParameters) {
  EXPECT_THROW(RenderCamera::perspective(Pose3::Identity(), 0.0, 1.0, 0.1, 10.0),
               std::invalid_argument);
  EXPECT_THROW(RenderCamera::perspective(Pose3::Identity(), 1.0, 1.0, 1.0, 0.5),
               std::invalid_argument);
  EXPECT_THROW(RenderCamera::lookAt({1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, 1.0, 1.0, 0.1, 10.0),
               std::invalid_argument);
  EXPECT_THROW(RenderCamera::topDown({0.0, 0.0}, -1.0, 1.0), std::invalid_argument);
}

TEST(RenderCamera, ViewMatrixMapsCameraAxesToGlEyeAxes) {
  const Pose3 X_WC = makePlanarPose(1.0, 2.0, 0.7, 0.5);
  const RenderCamera camera = RenderCamera::perspective(X_WC, 1.0, 1.5, 0.1, 10.0);
  const Eigen::Matrix4d view = camera.viewMatrix().cast<double>();
  const auto eye = [&](const Eigen::Vector3d& p_C) {
    return (view * (X_WC * p_C).homogeneous()).head<3>().eval();
  };
  EXPECT_TRUE(eye({1.0, 0.0, 0.0}).isApprox(Eigen::Vector3d(0.0, 0.0, -1.0), 1e-5));  // ahead
  EXPECT_TRUE(eye({0.0, 1.0, 0.0}).isApprox(Eigen::Vector3d(-1.0, 0.0, 0.0), 1e-5));  // left
  EXPECT_TRUE(eye({0.0, 0.0, 1.0}).isApprox(Eigen::Vector3d(0.0, 1.0, 0.0), 1e-5));   // up
}

}  // namespace
}  // namespace asr::sim
