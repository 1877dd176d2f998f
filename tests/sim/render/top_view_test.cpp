// The top view's map: world +x right, +y up, each cell state in its colour (sim/render/top_view.h).
#include "sim/render/top_view.h"

#include <gtest/gtest.h>

#include "sim/render/snapshot_style.h"
#include "tests/sim/render/golden.h"

namespace asr::sim {
namespace {

TEST(TopView, MapCellsShowTheirStateWherePlaced) {
  Scenario s;
  s.world.room_size = Eigen::Vector3d(4, 2, 2.5);
  s.world.boundary_walls = false;
  const Constellation c;
  OccupancyGrid map({0, 0}, 0.1, 40, 20, CellState::Free);
  map.fillBox({3.0, 0.2}, {3.8, 0.8}, CellState::Occupied);  // bottom right
  map.fillBox({0.0, 1.5}, {0.5, 2.0}, CellState::Unknown);   // top left
  const StepScene scene{s, c};
  StepRecord step;
  step.nbv_parameters = std::make_shared<const nbv::NbvParameters>();
  step.predictions = std::make_shared<const nbv::PredictedPoses>();
  step.before = step.reached = RobotConfiguration{2.0, 1.0, 0, 0, 0};
  step.cameras_before = step.cameras_reached = cameraPoses(s.robot.mount, step.before);

  Renderer renderer(200, 100, 1);
  MeshLibrary library;
  SceneMeshes meshes(renderer, library);
  const TopView top(renderer, map, 0.3);
  const Image image = top.render(renderer, meshes, scene, step, 200, 100, std::nullopt,
                                 Antialiasing::None, markLabelFontPx(100))
                          .image;
  // The view spans widthShown metres across 200 px, centred on the room.
  const double px_per_m = 200 / top.widthShown(s, 2.0);
  const auto pixel = [&](double x, double y) {
    return image.at(static_cast<int>(100 + (x - 2.0) * px_per_m),
                    static_cast<int>(50 - (y - 1.0) * px_per_m));
  };
  const auto near = [](Rgba8 a, const Rgba& b) {
    const Rgba8 e = toRgba8(b);
    return ::testing::AssertionResult(std::abs(a.r - e.r) <= 30 && std::abs(a.g - e.g) <= 30 &&
                                      std::abs(a.b - e.b) <= 30)
           << "pixel " << int(a.r) << " " << int(a.g) << " " << int(a.b) << ", expected "
           << int(e.r) << " " << int(e.g) << " " << int(e.b);
  };
  EXPECT_TRUE(near(pixel(3.4, 0.5), style::kMapOccupied));
  EXPECT_TRUE(near(pixel(0.2, 1.8), style::kMapUnknown));
  EXPECT_TRUE(near(pixel(2.88, 0.5), style::kMapInflated));  // just left of the block
  EXPECT_TRUE(near(pixel(1.5, 0.4), style::kMapFree));       // between two metre lines
  EXPECT_TRUE(near(pixel(1.0, 0.6), style::kGridLine));      // on the line x = 1 m
}

TEST(TopView, SampleDotsShrinkWithTheGrid) {
  EXPECT_GT(sampleDotRadius(1.0), sampleDotRadius(0.125));
  EXPECT_GE(sampleDotRadius(0.001), 0.01);
  // Over a whole room (1.16 cm a pixel) a 12.5 cm grid's dots are 2.5 px, a 6.25 cm grid's as
  // large as keeps them apart (0.4 of the spacing, 2.2 px), not the 0.9 px of the 1 cm floor.
  const double room_mpp = 0.0116;
  EXPECT_NEAR(sampleDotRadius(0.125, room_mpp), 2.5 * room_mpp, 1e-12);
  EXPECT_NEAR(sampleDotRadius(0.0625, room_mpp), 0.4 * 0.0625, 1e-12);
  EXPECT_DOUBLE_EQ(sampleDotRadius(0.02, room_mpp), 0.01);  // a 2 cm grid: the 1 cm floor
  // A close-up (2 mm a pixel) keeps a fifth of the spacing.
  EXPECT_DOUBLE_EQ(sampleDotRadius(0.125, 0.002), 0.2 * 0.125);
}

}  // namespace
}  // namespace asr::sim
