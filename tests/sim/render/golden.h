#pragma once
// Golden-image comparison for the render tests: tolerant of rasteriser differences at
// anti-aliased edges between Mesa versions, strict about everything else.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "sim/render/image.h"
#include "sim/render/image_io.h"

namespace asr::sim::testing {

// Compares `image` with tests/data/render/<name>: the sizes must match and at most 1 % of the
// channel values may differ by more than 24. With ASR_UPDATE_GOLDEN set, writes the file first
// (look at it before committing).
inline void expectMatchesGolden(const Image& image, const std::string& name) {
  const std::string path = std::string(ASR_TEST_DATA_DIR) + "/render/" + name;
  if (std::getenv("ASR_UPDATE_GOLDEN") != nullptr) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    writePng(image, path);
  }
  const Image expected = readPng(path);
  ASSERT_EQ(expected.width, image.width) << name;
  ASSERT_EQ(expected.height, image.height) << name;
  int differing = 0;
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    differing += std::abs(int(image.rgba[i]) - int(expected.rgba[i])) > 24 ? 1 : 0;
  }
  EXPECT_LE(differing, static_cast<int>(image.rgba.size() / 100)) << name;
}

// Pixels within `tolerance` of `color` in every channel.
inline int countNear(const Image& image, Rgba8 color, int tolerance = 6) {
  int n = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    n += std::abs(image.rgba[i] - color.r) <= tolerance &&
                 std::abs(image.rgba[i + 1] - color.g) <= tolerance &&
                 std::abs(image.rgba[i + 2] - color.b) <= tolerance
             ? 1
             : 0;
  }
  return n;
}

}  // namespace asr::sim::testing
