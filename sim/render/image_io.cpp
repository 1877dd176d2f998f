#include "sim/render/image_io.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/io/atomic_file.h"

// libpng, not OpenCV's imgcodecs: imgcodecs pulls in ~120 further shared libraries (GDAL, GDCM,
// HEIF, ...) whose loading and symbol binding cost every asr command about 0.25 s at start-up
// (docs/rendering.md). The settings are the ones OpenCV used for us: the "sub" filter, zlib's
// fastest level and its run-length strategy.

namespace asr::sim {
namespace {

// libpng reports errors by longjmp to the encoder's setjmp (C code cannot be unwound through);
// the message is kept for the exception thrown after it.
struct WriteState {
  std::string bytes;
  std::string error;
};

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* state = static_cast<WriteState*>(png_get_io_ptr(png));
  try {
    state->bytes.append(reinterpret_cast<const char*>(data), length);
  } catch (const std::exception&) {
    png_error(png, "out of memory");
  }
}

void flushNothing(png_structp) {}

void recordError(png_structp png, png_const_charp message) {
  static_cast<WriteState*>(png_get_error_ptr(png))->error = message;
  png_longjmp(png, 1);
}

void ignoreWarning(png_structp, png_const_charp) {}

// Encodes rows of `channels` bytes per pixel (3: RGB, 4: RGBA) into state.bytes; false (with
// state.error) when libpng fails. No object with a destructor lives in this frame after setjmp.
bool encode(const std::uint8_t* pixels, int width, int height, int channels, WriteState& state) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, recordError, ignoreWarning);
  if (png == nullptr) {
    state.error = "out of memory";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    if (state.error.empty()) state.error = "out of memory";
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &state, appendBytes, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, 1);     // Z_BEST_SPEED
  png_set_compression_strategy(png, 3);  // Z_RLE
  png_write_info(png, info);
  const std::size_t row_bytes = static_cast<std::size_t>(width) * channels;
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(pixels + y * row_bytes));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void writePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::runtime_error("writePng: invalid image (" + std::to_string(image.width) + " x " +
                             std::to_string(image.height) + ", " +
                             std::to_string(image.rgba.size()) + " bytes) for " + path);
  }
  // An opaque image is written without its alpha channel: the same pixels, a quarter less data
  // for zlib to compress (most pictures are opaque; readPng gives them alpha 255 again).
  bool opaque = true;
  for (std::size_t i = 3; i < image.rgba.size() && opaque; i += 4) opaque = image.rgba[i] == 255;
  WriteState state;
  bool encoded = false;
  if (opaque) {
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
    for (std::size_t p = 0, n = rgb.size() / 3; p < n; ++p) {
      std::memcpy(&rgb[3 * p], &image.rgba[4 * p], 3);
    }
    encoded = encode(rgb.data(), image.width, image.height, 3, state);
  } else {
    encoded = encode(image.rgba.data(), image.width, image.height, 4, state);
  }
  if (!encoded) {
    throw std::runtime_error("writePng: PNG encoding failed for " + path + ": " + state.error);
  }
  writeFileAtomically(path, state.bytes);
}

Image readPng(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("readPng: no such file " + path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("readPng: cannot open " + path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
    throw std::runtime_error("readPng: cannot read " + path + ": " + png.message);
  }
  if (png.format & PNG_FORMAT_FLAG_LINEAR) {  // 16 bit per channel
    png_image_free(&png);
    throw std::runtime_error("readPng: " + path + " is not 8 bit per channel");
  }
  // Grey, RGB and palette files become RGBA; missing alpha becomes 255.
  png.format = PNG_FORMAT_RGBA;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error("readPng: cannot read " + path + ": " + message);
  }
  return image;
}

}  // namespace asr::sim
