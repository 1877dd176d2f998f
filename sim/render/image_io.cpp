#include "sim/render/image_io.h"

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/io/atomic_file.h"

namespace asr::sim {

void writePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::runtime_error("writePng: invalid image (" + std::to_string(image.width) + " x " +
                             std::to_string(image.height) + ", " +
                             std::to_string(image.rgba.size()) + " bytes) for " + path);
  }
  // cv::Mat does not take const data; the conversion below only reads it.
  const cv::Mat rgba(image.height, image.width, CV_8UC4,
                     const_cast<std::uint8_t*>(image.rgba.data()));
  // An opaque image is written without its alpha channel: the same pixels, a quarter less data
  // for zlib to compress (most pictures are opaque; readPng gives them alpha 255 again).
  bool opaque = true;
  for (std::size_t i = 3; i < image.rgba.size() && opaque; i += 4) opaque = image.rgba[i] == 255;
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, opaque ? cv::COLOR_RGBA2BGR : cv::COLOR_RGBA2BGRA);
  std::vector<std::uint8_t> bytes;
  try {
    if (!cv::imencode(".png", bgr, bytes)) {
      throw std::runtime_error("writePng: PNG encoding failed for " + path);
    }
  } catch (const cv::Exception& e) {
    throw std::runtime_error("writePng: PNG encoding failed for " + path + ": " + e.what());
  }
  writeFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

Image readPng(const std::string& path) {
  // Checked here because imread only logs a warning and returns an empty matrix.
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("readPng: no such file " + path);
  }
  cv::Mat loaded;
  try {
    loaded = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("readPng: cannot read " + path + ": " + e.what());
  }
  if (loaded.empty()) {
    throw std::runtime_error("readPng: cannot read " + path + " (missing or not an image)");
  }
  if (loaded.depth() != CV_8U) {
    throw std::runtime_error("readPng: " + path + " is not 8 bit per channel");
  }
  Image image(loaded.cols, loaded.rows);
  cv::Mat rgba(loaded.rows, loaded.cols, CV_8UC4, image.rgba.data());
  switch (loaded.channels()) {
    case 1: cv::cvtColor(loaded, rgba, cv::COLOR_GRAY2RGBA); break;
    case 3: cv::cvtColor(loaded, rgba, cv::COLOR_BGR2RGBA); break;
    case 4: cv::cvtColor(loaded, rgba, cv::COLOR_BGRA2RGBA); break;
    default:
      throw std::runtime_error("readPng: " + path + " has " +
                               std::to_string(loaded.channels()) + " channels");
  }
  return image;
}

}  // namespace asr::sim
