#include "sim/render/image_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "sim/render/image.h"

namespace asr::sim {
namespace {

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("asr_image_io_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

// Every channel differs, so a swapped channel order or lost alpha shows.
Image pattern(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.set(x, y, {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 11),
                       static_cast<std::uint8_t>(x * y), static_cast<std::uint8_t>(255 - x - y)});
    }
  }
  return image;
}

TEST(Image, AccessorsCheckBounds) {
  Image image(3, 2, {1, 2, 3, 4});
  EXPECT_EQ(image.rgba.size(), 24u);
  EXPECT_EQ(image.at(2, 1), (Rgba8{1, 2, 3, 4}));
  image.set(2, 1, {9, 8, 7, 6});
  EXPECT_EQ(image.at(2, 1), (Rgba8{9, 8, 7, 6}));
  EXPECT_EQ(image.rgba[(1 * 3 + 2) * 4], 9);  // row-major, 4 bytes per pixel
  EXPECT_THROW(image.at(3, 0), std::out_of_range);
  EXPECT_THROW(image.set(0, -1, {}), std::out_of_range);
  EXPECT_THROW(Image(-1, 2), std::invalid_argument);
}

TEST(Image, ColourConversionRoundsAndClamps) {
  EXPECT_EQ(toRgba8({0.0f, 0.5f, 1.0f, 2.0f}), (Rgba8{0, 128, 255, 255}));
  EXPECT_EQ(toRgba8({-1.0f, 51.0f / 255.0f, 0.999f, 0.0f}), (Rgba8{0, 51, 255, 0}));
}

TEST_F(ImageIo, RoundTripIsExact) {
  const Image image = pattern(37, 23);
  writePng(image, path("a.png"));
  EXPECT_EQ(readPng(path("a.png")), image);
}

TEST_F(ImageIo, LeavesOnlyTheTargetFile) {
  writePng(pattern(4, 4), path("only.png"));
  writePng(pattern(5, 5), path("only.png"));  // overwrite in place
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename(), "only.png");
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_EQ(readPng(path("only.png")).width, 5);
}

TEST_F(ImageIo, OpaqueImagesAreBgrOnDiskTranslucentOnesBgra) {
  writePng(Image(2, 2, {255, 0, 0, 255}), path("red.png"));
  const cv::Mat opaque = cv::imread(path("red.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(opaque.type(), CV_8UC3);
  EXPECT_EQ(opaque.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(readPng(path("red.png")).at(1, 1), (Rgba8{255, 0, 0, 255}));

  Image half(2, 2, {255, 0, 0, 255});
  half.rgba[3] = 128;  // one translucent pixel keeps the alpha channel
  writePng(half, path("half.png"));
  const cv::Mat translucent = cv::imread(path("half.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(translucent.type(), CV_8UC4);
  EXPECT_EQ(translucent.at<cv::Vec4b>(0, 0), cv::Vec4b(0, 0, 255, 128));
  EXPECT_EQ(readPng(path("half.png")).at(0, 0), (Rgba8{255, 0, 0, 128}));
}

TEST_F(ImageIo, ReadsRgbAndGreyFilesAsOpaqueRgba) {
  cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));
  ASSERT_TRUE(cv::imwrite(path("bgr.png"), bgr));
  const Image rgb = readPng(path("bgr.png"));
  EXPECT_EQ(rgb.width, 3);
  EXPECT_EQ(rgb.height, 2);
  EXPECT_EQ(rgb.at(2, 1), (Rgba8{30, 20, 10, 255}));

  cv::Mat grey(2, 2, CV_8UC1, cv::Scalar(77));
  ASSERT_TRUE(cv::imwrite(path("grey.png"), grey));
  EXPECT_EQ(readPng(path("grey.png")).at(1, 1), (Rgba8{77, 77, 77, 255}));
}

TEST_F(ImageIo, ErrorsNameThePath) {
  const std::string missing = path("missing.png");
  try {
    readPng(missing);
    FAIL() << "read a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string unwritable = path("no/such/folder/x.png");
  try {
    writePng(pattern(2, 2), unwritable);
    FAIL() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos) << e.what();
  }
  EXPECT_THROW(writePng(Image(), path("empty.png")), std::runtime_error);
}

}  // namespace
}  // namespace asr::sim
