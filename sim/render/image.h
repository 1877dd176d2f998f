#pragma once
// An 8-bit RGBA image with row 0 at the top, and its pixel type.

#include <cstdint>
#include <vector>

#include "core/scenario/scenario.h"  // asr::Rgba, the project's float colour

namespace asr::sim {

struct Rgba8 {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 0;

  bool operator==(const Rgba8&) const = default;
};

// Rounds each component of `c` (clamped to [0, 1]) to the nearest of 0..255.
Rgba8 toRgba8(const Rgba& c);

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // row-major, row 0 at the top, 4 bytes per pixel

  Image() = default;
  // Throws std::invalid_argument for negative sizes.
  Image(int width, int height, Rgba8 fill = {});

  // Throw std::out_of_range outside the image.
  Rgba8 at(int x, int y) const;
  void set(int x, int y, Rgba8 value);

  bool operator==(const Image&) const = default;
};

// Copies `tile` into `canvas` with its top-left pixel at (x, y). Throws std::out_of_range unless
// the tile lies inside the canvas.
void paste(Image& canvas, const Image& tile, int x, int y);

}  // namespace asr::sim
