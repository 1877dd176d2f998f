#include "sim/render/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace asr::sim {
namespace {

std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

Rgba8 toRgba8(const Rgba& c) { return {toByte(c.r), toByte(c.g), toByte(c.b), toByte(c.a)}; }

Image::Image(int w, int h, Rgba8 fill) : width(w), height(h) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("Image: negative size " + std::to_string(w) + " x " +
                                std::to_string(h));
  }
  rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = fill.a;
  }
}

namespace {

std::size_t offsetOf(const Image& image, int x, int y) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) {
    throw std::out_of_range("Image: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside " + std::to_string(image.width) + " x " +
                            std::to_string(image.height));
  }
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
          static_cast<std::size_t>(x)) *
         4;
}

}  // namespace

Rgba8 Image::at(int x, int y) const {
  const std::size_t i = offsetOf(*this, x, y);
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void Image::set(int x, int y, Rgba8 value) {
  const std::size_t i = offsetOf(*this, x, y);
  rgba[i] = value.r;
  rgba[i + 1] = value.g;
  rgba[i + 2] = value.b;
  rgba[i + 3] = value.a;
}

void paste(Image& canvas, const Image& tile, int x, int y) {
  if (x < 0 || y < 0 || x + tile.width > canvas.width || y + tile.height > canvas.height) {
    throw std::out_of_range("paste: " + std::to_string(tile.width) + " x " +
                            std::to_string(tile.height) + " at (" + std::to_string(x) + ", " +
                            std::to_string(y) + ") outside " + std::to_string(canvas.width) +
                            " x " + std::to_string(canvas.height));
  }
  if (tile.width == 0) return;
  const std::size_t row_bytes = static_cast<std::size_t>(tile.width) * 4;
  for (int row = 0; row < tile.height; ++row) {
    std::copy_n(tile.rgba.begin() + static_cast<std::ptrdiff_t>(row * row_bytes), row_bytes,
                canvas.rgba.begin() + static_cast<std::ptrdiff_t>(offsetOf(canvas, x, y + row)));
  }
}

}  // namespace asr::sim
