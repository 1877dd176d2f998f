#include "sim/render/image_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <png.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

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
      image.set(x, y,
                {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 11),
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

// The colour type in a PNG file's IHDR chunk (byte 25): 2 = RGB, 6 = RGBA.
int pngColourType(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<char> head(26);
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  return in ? static_cast<unsigned char>(head[25]) : -1;
}

// A file written by libpng's own simplified API, in `format` (grey, RGB, ...).
void writeForeignPng(const std::string& file, int width, int height, png_uint_32 format,
                     const std::vector<std::uint8_t>& pixels) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = format;
  ASSERT_TRUE(png_image_write_to_file(&image, file.c_str(), 0, pixels.data(), 0, nullptr))
      << image.message;
}

TEST_F(ImageIo, OpaqueImagesAreRgbOnDiskTranslucentOnesRgba) {
  writePng(Image(2, 2, {255, 0, 0, 255}), path("red.png"));
  EXPECT_EQ(pngColourType(path("red.png")), PNG_COLOR_TYPE_RGB);
  EXPECT_EQ(readPng(path("red.png")).at(1, 1), (Rgba8{255, 0, 0, 255}));

  Image half(2, 2, {255, 0, 0, 255});
  half.rgba[3] = 128;  // one translucent pixel keeps the alpha channel
  writePng(half, path("half.png"));
  EXPECT_EQ(pngColourType(path("half.png")), PNG_COLOR_TYPE_RGB_ALPHA);
  const Image read = readPng(path("half.png"));
  EXPECT_EQ(read.at(0, 0), (Rgba8{255, 0, 0, 128}));
  EXPECT_EQ(read.at(1, 0), (Rgba8{255, 0, 0, 255}));
}

TEST_F(ImageIo, ReadsRgbAndGreyFilesAsOpaqueRgba) {
  std::vector<std::uint8_t> rgb;
  for (int i = 0; i < 6; ++i) rgb.insert(rgb.end(), {30, 20, 10});
  writeForeignPng(path("rgb.png"), 3, 2, PNG_FORMAT_RGB, rgb);
  const Image colour = readPng(path("rgb.png"));
  EXPECT_EQ(colour.width, 3);
  EXPECT_EQ(colour.height, 2);
  EXPECT_EQ(colour.at(2, 1), (Rgba8{30, 20, 10, 255}));

  writeForeignPng(path("grey.png"), 2, 2, PNG_FORMAT_GRAY, {77, 77, 77, 77});
  EXPECT_EQ(readPng(path("grey.png")).at(1, 1), (Rgba8{77, 77, 77, 255}));
}

TEST_F(ImageIo, RejectsSixteenBitAndCorruptFiles) {
  std::vector<std::uint8_t> wide(2 * 2 * 2 * 3, 0x40);  // 16-bit RGB
  writeForeignPng(path("wide.png"), 2, 2, PNG_FORMAT_RGB | PNG_FORMAT_FLAG_LINEAR, wide);
  EXPECT_THROW(readPng(path("wide.png")), std::runtime_error);

  std::ofstream(path("junk.png"), std::ios::binary) << "not a png at all";
  try {
    readPng(path("junk.png"));
    FAIL() << "read a file that is not a PNG";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path("junk.png")), std::string::npos) << e.what();
  }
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
